#pragma once
// A rendered picture is there, has the expected size and is not blank: the
// grey level varies (standard deviation > 5) and more than 1 % of the pixels
// are not white — the check of TestReport and of the report command test.
#include "TestingMacros.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace fctest {

inline bool CheckPicture(const std::string& path, int width, int height)
{
  if (!FileExists(path))
  {
    std::fprintf(stderr, "%s is missing\n", path.c_str());
    return false;
  }
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    std::fprintf(stderr, "%s is not a PNG file\n", path.c_str());
    return false;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* pixels = image->GetPointData()->GetScalars();
  if (!pixels || dims[0] != width || dims[1] != height)
  {
    std::fprintf(stderr, "%s: %d x %d, expected %d x %d\n", path.c_str(), dims[0], dims[1], width, height);
    return false;
  }
  const int components = std::min(3, pixels->GetNumberOfComponents());
  double sum = 0, sumSquares = 0;
  long nonWhite = 0;
  const vtkIdType n = pixels->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double grey = 0;
    for (int c = 0; c < components; ++c) { grey += pixels->GetComponent(i, c) / components; }
    sum += grey;
    sumSquares += grey * grey;
    nonWhite += grey < 250 ? 1 : 0;
  }
  const double mean = sum / n, deviation = std::sqrt(std::max(0.0, sumSquares / n - mean * mean));
  std::printf("%s: %d x %d, grey level %.1f +- %.1f, %.1f %% not white\n", path.c_str(), dims[0], dims[1], mean,
    deviation, 100.0 * nonWhite / n);
  return deviation > 5.0 && nonWhite > n / 100;
}

} // namespace fctest
