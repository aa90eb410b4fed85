// flowcenterline path (being written).
#include "Commands.h"
#include "Errors.h"

namespace fc {

int RunPathCommand(int, char**)
{
  throw InputError("the path command is not available yet");
}

} // namespace fc
