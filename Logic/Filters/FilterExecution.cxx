#include "FilterExecution.h"
#include "Errors.h"

#include <vtkSetGet.h>

#include <algorithm>

namespace fc {

FilterExecution::FilterExecution(vtkAlgorithm* algorithm, std::atomic<bool>* cancelFlag)
  : Algorithm(algorithm)
  , CancelFlag(cancelFlag)
  , Owner(std::this_thread::get_id())
  , Reported(std::make_shared<double>(0.0))
{
  // The flag follows AbortExecute: an abort requested before the run holds,
  // and an earlier run's abort does not outlive SetAbortExecute(0).
  *cancelFlag = algorithm->GetAbortExecute() != 0;
}

Progress FilterExecution::StageProgress(double begin, double end) const
{
  vtkAlgorithm* algorithm = this->Algorithm;
  std::atomic<bool>* cancel = this->CancelFlag;
  const std::thread::id owner = this->Owner;
  std::shared_ptr<double> reported = this->Reported;
  return Progress(
    [=](const std::string& stage, double fraction, const std::string&) {
      if (std::this_thread::get_id() != owner)
      {
        return;
      }
      const double overall = begin + (end - begin) * std::min(1.0, std::max(0.0, fraction));
      if (overall > *reported)
      {
        *reported = overall;
        algorithm->SetProgressText(stage.c_str());
        algorithm->UpdateProgress(overall);
      }
      // An observer of ProgressEvent may have called SetAbortExecute(1).
      if (algorithm->GetAbortExecute())
      {
        *cancel = true;
      }
    },
    cancel);
}

int FailWithError(vtkAlgorithm* algorithm, const std::string& message)
{
  vtkErrorWithObjectMacro(algorithm, << message);
  return 0;
}

int FilterExecution::Fail(const std::string& message, std::string& errorMessage) const
{
  errorMessage = message;
  return FailWithError(this->Algorithm, message);
}

} // namespace fc
