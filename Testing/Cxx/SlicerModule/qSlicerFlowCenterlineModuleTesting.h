#pragma once
// What the module tests share: the module's widget on Slicer's application
// scene, made ready as the application makes it (a selection node; the
// markups node classes, which the curves need), shown and entered. Slicer's
// CLI logic loads a run's outputs through the application logic, into that
// scene. With CLI support, Apply runs the FlowCenterlineCLI given (the module
// is not loaded from a folder here, so it cannot find it itself).
#include <vtkSlicerConfigure.h> // Slicer_BUILD_CLI_SUPPORT

#include "qSlicerFlowCenterlineModule.h"
#include "qSlicerFlowCenterlineModuleWidget.h"
#ifdef Slicer_BUILD_CLI_SUPPORT
#include "qSlicerFlowCenterlineCLIRunner.h"
#endif

#include <qSlicerApplication.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLSelectionNode.h>
#include <vtkNew.h>
#include <vtkSlicerMarkupsLogic.h>

#include <QString>
#include <iostream>

class qSlicerFlowCenterlineModuleTesting
{
public:
  // cli: the FlowCenterlineCLI executable, or null.
  qSlicerFlowCenterlineModuleTesting(qSlicerApplication& app, const char* cli)
  {
    this->Scene = app.mrmlScene();
    if (!this->Scene->GetFirstNodeByClass("vtkMRMLSelectionNode"))
    {
      vtkNew<vtkMRMLSelectionNode> selection; // for the markups logic
      selection->SetSingletonTag("Singleton");
      this->Scene->AddNode(selection);
    }
    this->MarkupsLogic->SetMRMLScene(this->Scene); // registers the markups node classes
    this->Module.setMRMLScene(this->Scene);
    this->Module.logic(); // creates and registers the logic's node classes
    this->Widget = dynamic_cast<qSlicerFlowCenterlineModuleWidget*>(this->Module.widgetRepresentation());
    if (!this->Widget)
    {
      std::cerr << "no module widget" << std::endl;
      return;
    }
    this->Widget->show();
    this->Widget->enter();
#ifdef Slicer_BUILD_CLI_SUPPORT
    this->Runner = qobject_cast<qSlicerFlowCenterlineCLIRunner*>(this->Widget->cliRunner());
    if (this->Runner && cli)
    {
      this->Runner->setExecutable(QString::fromLocal8Bit(cli));
    }
#else
    (void)cli;
#endif
  }
  ~qSlicerFlowCenterlineModuleTesting()
  {
    if (this->Widget)
    {
      this->Widget->exit();
    }
  }

  vtkMRMLScene* Scene = nullptr;
  qSlicerFlowCenterlineModuleWidget* Widget = nullptr; // null: the module made none
#ifdef Slicer_BUILD_CLI_SUPPORT
  qSlicerFlowCenterlineCLIRunner* Runner = nullptr;
#endif

private:
  vtkNew<vtkSlicerMarkupsLogic> MarkupsLogic;
  qSlicerFlowCenterlineModule Module;
};
