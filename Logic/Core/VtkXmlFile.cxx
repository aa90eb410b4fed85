#include "VtkXmlFile.h"

#include "AtomicFile.h"
#include "Errors.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkXMLWriter.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace fc {

namespace {

// Collects VTK error messages instead of letting VTK print them, keeping
// only what went wrong (not VTK's source file and line).
struct ErrorCollector {
  std::string Messages;
  static void Callback(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorCollector*>(clientData);
    if (!callData)
    {
      return;
    }
    std::istringstream lines(static_cast<const char*>(callData));
    std::string line;
    while (std::getline(lines, line))
    {
      if (line.empty() || line.rfind("ERROR: In ", 0) == 0)
      {
        continue;
      }
      const size_t prefix = line.find("): ");
      if (line.rfind("vtk", 0) == 0 && prefix != std::string::npos)
      {
        line = line.substr(prefix + 3);
      }
      self->Messages += (self->Messages.empty() ? "" : "; ") + line;
    }
  }
};

} // namespace

void RequireWritableFolder(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string(".") : path.substr(0, std::max<size_t>(slash, 1));
  std::error_code error;
  if (!std::filesystem::is_directory(std::filesystem::u8path(folder), error))
  {
    throw InputError(path + ": cannot be written: the folder " + folder + " does not exist");
  }
  if (!vtksys::SystemTools::TestFileAccess(folder, vtksys::TEST_FILE_WRITE))
  {
    throw InputError(path + ": cannot be written: the folder " + folder + " is not writable");
  }
}

void WriteVtkXmlFile(vtkXMLWriter* writer, vtkDataObject* data, const std::string& path)
{
  if (!data)
  {
    throw ComputeError(path + ": nothing to write");
  }
  RequireWritableFolder(path);
  AtomicFile file(path);
  ErrorCollector errors;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback(&ErrorCollector::Callback);
  const unsigned long writerObserver = writer->AddObserver(vtkCommand::ErrorEvent, onError);
  const unsigned long executiveObserver = writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, onError);
  writer->SetInputData(data);
  writer->SetFileName(file.TemporaryPath().c_str());
  const bool written = writer->Write() == 1 && writer->GetErrorCode() == 0;
  writer->RemoveObserver(writerObserver);
  writer->GetExecutive()->RemoveObserver(executiveObserver);
  if (!written)
  {
    throw InputError(path + ": could not be written" +
      (errors.Messages.empty() ? std::string(" (disk full?)") : ": " + errors.Messages));
  }
  file.Commit();
}

} // namespace fc
