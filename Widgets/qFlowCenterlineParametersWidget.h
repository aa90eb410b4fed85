#pragma once
#include "qFlowCenterlineWidgetsExport.h"
// The "Advanced" parameters of a run: levels, tree thresholds, mesh size and
// fluid. Every field has a tooltip saying what it changes and in which unit;
// the defaults are those of fc::PipelineParameters.
#include "FlowCenterlinePipeline.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

class FC_WIDGETS_EXPORT qFlowCenterlineParametersWidget : public QWidget {
  Q_OBJECT
public:
  explicit qFlowCenterlineParametersWidget(QWidget* parent = nullptr);

  // Endpoints are left empty: the panel owns them.
  fc::PipelineParameters parameters() const;
  void setParameters(const fc::PipelineParameters& parameters);

  QSpinBox* levelsSpinBox() const { return this->Levels; }
  QDoubleSpinBox* cellsAcrossSpinBox() const { return this->CellsAcross; }

signals:
  void parametersChanged();

private:
  QSpinBox* Levels = nullptr;
  QDoubleSpinBox* LinkFactor = nullptr;
  QDoubleSpinBox* Thres1 = nullptr;
  QDoubleSpinBox* Thres2 = nullptr;
  QCheckBox* Retetrahedralize = nullptr;
  QDoubleSpinBox* MinQuality = nullptr;
  QDoubleSpinBox* CellsAcross = nullptr;
  QCheckBox* IntersectionCheck = nullptr;
  QComboBox* FlowModel = nullptr;
  QDoubleSpinBox* Viscosity = nullptr;
  QDoubleSpinBox* Density = nullptr;
  QDoubleSpinBox* InletSpeed = nullptr;
};
