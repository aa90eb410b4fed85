// flowcenterline batch (being written).
#include "Commands.h"
#include "Errors.h"

namespace fc {

int RunBatchCommand(int, char**)
{
  throw InputError("the batch command is not available yet");
}

} // namespace fc
