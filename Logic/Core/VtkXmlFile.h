#pragma once
// Every VTK XML file the project writes goes through here: the folder is
// checked first and named when it is missing or read-only, the file is
// written beside its final name and renamed only when complete (AtomicFile),
// and VTK's own error text becomes part of one InputError instead of
// reaching the console.
#include <string>

class vtkDataObject;
class vtkXMLWriter;

namespace fc {

// Throws InputError naming path's folder when it does not exist or is not
// writable: what a writer would otherwise fail on with VTK's own words.
void RequireWritableFolder(const std::string& path);

// writer: configured (compression, data mode); its input and file name are set here.
void WriteVtkXmlFile(vtkXMLWriter* writer, vtkDataObject* data, const std::string& path);

} // namespace fc
