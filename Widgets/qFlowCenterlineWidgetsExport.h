#pragma once
// Export macro of the Widgets/ classes. The standalone build links them
// statically: nothing to export. Inside Slicer they are the module's shared
// widgets library, whose export header Slicer's CMake macro generates.
#ifdef FLOWCENTERLINE_WIDGETS_SHARED
#include "qSlicerFlowCenterlineModuleWidgetsExport.h"
#define FC_WIDGETS_EXPORT Q_SLICER_MODULE_FLOWCENTERLINE_WIDGETS_EXPORT
#else
#define FC_WIDGETS_EXPORT
#endif
