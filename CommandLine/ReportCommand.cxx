// flowcenterline report (being written).
#include "Commands.h"
#include "Errors.h"

namespace fc {

int RunReportCommand(int, char**)
{
  throw InputError("the report command is not available yet");
}

} // namespace fc
