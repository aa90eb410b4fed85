#pragma once
// The one place that includes ITK. ITK 5.2 bundles its own Eigen, which
// cannot share a translation unit with Eigen 3.4, so this header and its
// source use neither Eigen nor any header that includes it.
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <map>
#include <string>

namespace fc {

struct ItkVolume {
  vtkSmartPointer<vtkImageData> Values; // float scalars of one layer, origin 0, spacing 1
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // row-major
  unsigned int Layers = 1;
};

// Reads layer `layer` (the pixel component) of a 3-D image. Throws
// InputError naming path: unreadable file, an image that is not 3-D, an
// absent layer.
ItkVolume ReadItkVolume(const std::string& path, int layer);

// The text fields of an image's header as ITK reads them: for NRRD every
// "key:=value" pair, NRRD's escapes (a backslash written twice, \n for a
// line break) undone. Throws InputError naming path when no ITK IO reads it.
std::map<std::string, std::string> ReadImageHeaderFields(const std::string& path);

// Registers ITK's NRRD, NIfTI and MetaImage IO (once; ReadItkVolume calls it).
// Needed where ITK_NO_IO_FACTORY_REGISTER_MANAGER is set, as in a Slicer
// extension build; harmless elsewhere.
void RegisterImageIOFactories();

} // namespace fc
