#pragma once
// The "Flow Centerline" loadable module (category Vascular Modeling): the
// Qt plugin Slicer loads, tying the logic to the module widget.
#include "qSlicerLoadableModule.h"
#include "qSlicerFlowCenterlineModuleExport.h"

#include <string>

class qSlicerFlowCenterlineModulePrivate;

class Q_SLICER_QTMODULES_FLOWCENTERLINE_EXPORT qSlicerFlowCenterlineModule : public qSlicerLoadableModule
{
  Q_OBJECT
  Q_PLUGIN_METADATA(IID "org.slicer.modules.loadable.qSlicerLoadableModule/1.0");
  Q_INTERFACES(qSlicerLoadableModule);

public:
  typedef qSlicerLoadableModule Superclass;
  explicit qSlicerFlowCenterlineModule(QObject* parent = nullptr);
  ~qSlicerFlowCenterlineModule() override;

  qSlicerGetTitleMacro(tr("Flow Centerline"));
  QString helpText() const override;
  QString acknowledgementText() const override;
  QStringList contributors() const override;
  QIcon icon() const override;
  QStringList categories() const override;
  QStringList dependencies() const override;

  // flowcenterline-tetgen beside the module's library (modulePath), else
  // beside Slicer or in the build tree; empty when none is there.
  static std::string FindTetGenExecutable(const QString& modulePath);

protected:
  void setup() override;
  qSlicerAbstractModuleRepresentation* createWidgetRepresentation() override;
  vtkMRMLAbstractLogic* createLogic() override;

private:
  Q_DISABLE_COPY(qSlicerFlowCenterlineModule);
};
