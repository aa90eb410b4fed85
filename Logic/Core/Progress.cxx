#include "Progress.h"
#include "Errors.h"

namespace fc {

void Progress::Report(const std::string& stage, double fraction, const std::string& detail) const
{
  this->Check();
  if (this->CallbackFunction)
  {
    this->CallbackFunction(stage, fraction, detail);
  }
}

void Progress::Check() const
{
  if (this->CancelRequested())
  {
    throw Cancelled();
  }
}

} // namespace fc
