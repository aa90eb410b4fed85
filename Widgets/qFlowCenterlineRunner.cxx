#include "qFlowCenterlineRunner.h"

qFlowCenterlineRunner::qFlowCenterlineRunner(QObject* parent)
  : QObject(parent)
{
}

qFlowCenterlineRunner::~qFlowCenterlineRunner() = default;
