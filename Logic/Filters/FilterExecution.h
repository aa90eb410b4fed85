#pragma once
// What every filter of this folder does around its fc:: stage inside
// RequestData: progress mapped onto vtkAlgorithm::UpdateProgress, cancellation
// through AbortExecute, and the stage's exceptions turned into a
// vtkErrorMacro-style error (RequestData returns 0) with the message kept for
// GetErrorMessage().
#include "Errors.h"
#include "Progress.h"

#include <vtkAlgorithm.h>

#include <atomic>
#include <memory>
#include <string>
#include <thread>

namespace fc {

class FilterExecution {
public:
  // cancelFlag: the filter's flag, set by its SetAbortExecute (from any thread).
  FilterExecution(vtkAlgorithm* algorithm, std::atomic<bool>* cancelFlag);

  // A Progress whose stage fractions 0..1 move the algorithm's progress over
  // [begin, end]. Reports from other threads than the executing one only
  // check for cancellation (VTK observers expect the pipeline's thread), and
  // the progress never moves backwards (a stage may restart its fractions).
  Progress StageProgress(double begin, double end) const;

  // Runs work(). Returns 1 when it finished or was cancelled (cancelled() is
  // then true and the caller leaves its outputs empty), 0 after an
  // fc::InputError, fc::ComputeError or other exception, whose message goes
  // to errorMessage and to vtkErrorWithObjectMacro.
  template <class Work>
  int Run(Work&& work, std::string& errorMessage);
  bool WasCancelled() const { return this->Stopped; }
  // What the last Run failed on: the filters' ErrorKind values.
  int ErrorKind() const { return this->Kind; }

private:
  int Fail(const std::string& message, std::string& errorMessage) const;

  vtkAlgorithm* Algorithm;
  std::atomic<bool>* CancelFlag;
  std::thread::id Owner;
  std::shared_ptr<double> Reported; // the highest progress sent so far
  bool Stopped = false;
  int Kind = 0;
};

// GetErrorKind() of the filters: which fc:: error the message comes from (the
// command line maps them to exit codes 2 and 3).
enum FilterErrorKind : int { NoFilterError = 0, FilterInputError = 1, FilterComputeError = 2, FilterOtherError = 3 };

int FailWithError(vtkAlgorithm* algorithm, const std::string& message);

template <class Work>
int FilterExecution::Run(Work&& work, std::string& errorMessage)
{
  errorMessage.clear();
  this->Stopped = false;
  this->Kind = NoFilterError;
  try
  {
    work();
    return 1;
  }
  catch (const fc::Cancelled&)
  {
    this->Stopped = true;
    return 1;
  }
  catch (const fc::InputError& error)
  {
    this->Kind = FilterInputError;
    return this->Fail(error.what(), errorMessage);
  }
  catch (const fc::ComputeError& error)
  {
    this->Kind = FilterComputeError;
    return this->Fail(error.what(), errorMessage);
  }
  catch (const std::exception& error)
  {
    this->Kind = FilterOtherError;
    return this->Fail(error.what(), errorMessage);
  }
}

} // namespace fc
