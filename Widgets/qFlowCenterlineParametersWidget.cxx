#include "qFlowCenterlineParametersWidget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>

#include <algorithm>

namespace {

QDoubleSpinBox* MakeDoubleSpinBox(double minimum, double maximum, int decimals, double step, const QString& suffix,
  const QString& toolTip)
{
  auto* box = new QDoubleSpinBox;
  box->setRange(minimum, maximum);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setSuffix(suffix);
  box->setToolTip(toolTip);
  return box;
}

} // namespace

qFlowCenterlineParametersWidget::qFlowCenterlineParametersWidget(QWidget* parent)
  : QWidget(parent)
{
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);

  this->Levels = new QSpinBox;
  this->Levels->setRange(0, 2000);
  this->Levels->setSpecialValueText(tr("Automatic"));
  this->Levels->setToolTip(tr("Number of isobaric levels (paper: n). More levels give more centers along "
                              "each branch and a slower run. Automatic: about one level per half radius of "
                              "vessel length. Unit: count."));
  form->addRow(tr("Isobaric levels:"), this->Levels);

  this->LinkFactor = MakeDoubleSpinBox(0.1, 20, 2, 0.1, QString(),
    tr("R' = factor x local radius: the largest step between two linked isobar centers when the tree "
       "is built. Raise it when a branch is cut short; lower it when branches cross-link. Unit: "
       "multiple of the local radius (dimensionless)."));
  form->addRow(tr("Link factor R':"), this->LinkFactor);

  this->Thres1 = MakeDoubleSpinBox(0, 180, 1, 5, tr(" deg"),
    tr("Thres1: thinning drops a tree node where the path turns by more than this angle (zig-zags "
       "near bifurcations). 180 disables the rule. Unit: degrees."));
  form->addRow(tr("Thinning angle Thres1:"), this->Thres1);

  this->Thres2 = MakeDoubleSpinBox(0, 10, 3, 0.05, QString(),
    tr("Thres2 = factor x local radius: thinning drops a node closer than this to the previous one. "
       "0 disables the rule. Unit: multiple of the local radius (dimensionless)."));
  form->addRow(tr("Thinning distance Thres2:"), this->Thres2);

  this->Retetrahedralize = new QCheckBox(tr("Re-tetrahedralize pressure samples"));
  this->Retetrahedralize->setToolTip(tr("The paper's variant: march the isobars on a Delaunay "
                                        "tetrahedralization of the pressure samples (slivers below q' removed) "
                                        "instead of the lumen mesh itself. Slower."));
  form->addRow(QString(), this->Retetrahedralize);

  this->MinQuality = MakeDoubleSpinBox(0, 1, 3, 0.05, QString(),
    tr("q': with re-tetrahedralization, tetrahedra of quality q = 12/sqrt(2) V / l_rms^3 at or below "
       "this value are dropped (1 = regular tetrahedron). Unit: dimensionless, 0..1."));
  form->addRow(tr("Minimum quality q':"), this->MinQuality);

  this->CellsAcross = MakeDoubleSpinBox(2, 40, 1, 1, QString(),
    tr("Lumen mesh size: tetrahedra across the local vessel diameter. More cells: a more accurate "
       "pressure field and a slower run (about cubic). Unit: cells per diameter."));
  form->addRow(tr("Mesh cells across:"), this->CellsAcross);

  this->IntersectionCheck = new QCheckBox(tr("Check self-intersections"));
  this->IntersectionCheck->setToolTip(tr("Look for self-intersecting triangles before meshing and name a "
                                         "point where the surface crosses itself. Without it such a surface "
                                         "still fails, with an error from the mesher, a little later."));
  form->addRow(QString(), this->IntersectionCheck);

  this->FlowModel = new QComboBox;
  this->FlowModel->addItem(tr("Stokes"));
  this->FlowModel->addItem(tr("Navier-Stokes"));
  this->FlowModel->setToolTip(tr("Stokes (default) ignores inertia: the pressure field depends on the "
                                 "geometry only. Navier-Stokes adds the convective term at the inlet speed."));
  form->addRow(tr("Flow model:"), this->FlowModel);

  this->Viscosity = MakeDoubleSpinBox(1e-5, 10, 5, 0.0005, tr(" Pa*s"),
    tr("Dynamic viscosity of the fluid (blood: 0.0035). Scales the pressure; the centerline does not "
       "change under Stokes flow. Unit: Pa*s."));
  form->addRow(tr("Viscosity:"), this->Viscosity);

  this->Density = MakeDoubleSpinBox(1, 20000, 1, 10, tr(" kg/m^3"),
    tr("Fluid density (blood: 1060). Used by Navier-Stokes only. Unit: kg/m^3."));
  form->addRow(tr("Density:"), this->Density);

  this->InletSpeed = MakeDoubleSpinBox(1e-3, 1e5, 3, 10, tr(" mm/s"),
    tr("Mean inflow speed through the inlet cap. Scales the pressure; matters for Navier-Stokes. "
       "Unit: mm/s."));
  form->addRow(tr("Inlet speed:"), this->InletSpeed);

  this->setParameters(fc::PipelineParameters());

  connect(this->Retetrahedralize, &QCheckBox::toggled, this->MinQuality, &QWidget::setEnabled);
  connect(this->FlowModel, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    [this](int index) { this->Density->setEnabled(index == 1); });
  for (QDoubleSpinBox* box : { this->LinkFactor, this->Thres1, this->Thres2, this->MinQuality, this->CellsAcross,
         this->Viscosity, this->Density, this->InletSpeed })
  {
    connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
      &qFlowCenterlineParametersWidget::parametersChanged);
  }
  connect(this->Levels, QOverload<int>::of(&QSpinBox::valueChanged), this,
    &qFlowCenterlineParametersWidget::parametersChanged);
  for (QCheckBox* box : { this->Retetrahedralize, this->IntersectionCheck })
  {
    connect(box, &QCheckBox::toggled, this, &qFlowCenterlineParametersWidget::parametersChanged);
  }
  connect(this->FlowModel, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    &qFlowCenterlineParametersWidget::parametersChanged);
}

fc::PipelineParameters qFlowCenterlineParametersWidget::parameters() const
{
  fc::PipelineParameters p;
  p.Centerline.NumberOfLevels = this->Levels->value();
  p.Centerline.Tree.LinkRadiusFactor = this->LinkFactor->value();
  p.Centerline.Tree.ThinningAngleDegrees = this->Thres1->value();
  p.Centerline.Tree.ThinningDistanceFactor = this->Thres2->value();
  p.Centerline.RetetrahedralizeSamples = this->Retetrahedralize->isChecked();
  p.Centerline.MinimumTetrahedronQuality = this->MinQuality->value();
  p.Mesh.CellsAcrossDiameter = this->CellsAcross->value();
  fc::KeepSurfaceAtRequestedSize(p.Mesh);
  p.Mesh.CheckSelfIntersections = this->IntersectionCheck->isChecked();
  p.Flow.FlowModel =
    this->FlowModel->currentIndex() == 1 ? fc::FlowParameters::Model::NavierStokes : fc::FlowParameters::Model::Stokes;
  p.Flow.Viscosity = this->Viscosity->value();
  p.Flow.Density = this->Density->value();
  p.Flow.InletSpeed = this->InletSpeed->value();
  return p;
}

void qFlowCenterlineParametersWidget::setParameters(const fc::PipelineParameters& p)
{
  this->Levels->setValue(p.Centerline.NumberOfLevels);
  this->LinkFactor->setValue(p.Centerline.Tree.LinkRadiusFactor);
  this->Thres1->setValue(p.Centerline.Tree.ThinningAngleDegrees);
  this->Thres2->setValue(p.Centerline.Tree.ThinningDistanceFactor);
  this->Retetrahedralize->setChecked(p.Centerline.RetetrahedralizeSamples);
  this->MinQuality->setValue(p.Centerline.MinimumTetrahedronQuality);
  this->MinQuality->setEnabled(p.Centerline.RetetrahedralizeSamples);
  this->CellsAcross->setValue(p.Mesh.CellsAcrossDiameter);
  this->IntersectionCheck->setChecked(p.Mesh.CheckSelfIntersections);
  const bool navierStokes = p.Flow.FlowModel == fc::FlowParameters::Model::NavierStokes;
  this->FlowModel->setCurrentIndex(navierStokes ? 1 : 0);
  this->Viscosity->setValue(p.Flow.Viscosity);
  this->Density->setValue(p.Flow.Density);
  this->Density->setEnabled(navierStokes);
  this->InletSpeed->setValue(p.Flow.InletSpeed);
}
