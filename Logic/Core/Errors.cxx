#include "Errors.h"

#include <cstdio>

namespace fc {

namespace {
thread_local MessagePointFrame CurrentFrame = MessagePointFrame::File;
}

ScopedMessagePointFrame::ScopedMessagePointFrame(MessagePointFrame frame)
  : Previous(CurrentFrame)
{
  CurrentFrame = frame;
}

ScopedMessagePointFrame::~ScopedMessagePointFrame()
{
  CurrentFrame = this->Previous;
}

std::string FormatPoint(const double p[3])
{
  char buffer[112];
  if (CurrentFrame == MessagePointFrame::SlicerRas)
  {
    std::snprintf(buffer, sizeof(buffer), "RAS (%.2f, %.2f, %.2f)", -p[0] + 0.0, -p[1] + 0.0, p[2]);
  }
  else
  {
    std::snprintf(buffer, sizeof(buffer), "(%.2f, %.2f, %.2f)", p[0], p[1], p[2]);
  }
  return buffer;
}

} // namespace fc
