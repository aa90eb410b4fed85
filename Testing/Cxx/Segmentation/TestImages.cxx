#include "TestImages.h"

#include <itkImage.h>
#include <itkImageFileWriter.h>

#include "ItkVolumeReader.h"

namespace fctest {

template <unsigned int D>
void Write(const std::string& path, const std::vector<int>& dims, const std::vector<float>& values,
  const double spacing[3], const double origin[3], const double direction[9])
{
  using ImageType = itk::Image<float, D>;
  auto image = ImageType::New();
  typename ImageType::SizeType size;
  typename ImageType::SpacingType s;
  typename ImageType::PointType o;
  typename ImageType::DirectionType m;
  for (unsigned int r = 0; r < D; ++r)
  {
    size[r] = dims[r];
    s[r] = spacing[r];
    o[r] = origin[r];
    for (unsigned int c = 0; c < D; ++c)
    {
      m[r][c] = direction[3 * r + c];
    }
  }
  image->SetRegions(size);
  image->SetSpacing(s);
  image->SetOrigin(o);
  image->SetDirection(m);
  image->Allocate();
  std::copy(values.begin(), values.end(), image->GetBufferPointer());
  fc::RegisterImageIOFactories(); // as the reader does: a Slicer extension build registers none
  auto writer = itk::ImageFileWriter<ImageType>::New();
  writer->SetFileName(path);
  writer->SetInput(image);
  writer->Update();
}

void WriteFloatVolume(const std::string& path, const std::vector<int>& dims, const std::vector<float>& values,
  const double spacing[3], const double origin[3], const double direction[9])
{
  if (dims.size() == 2)
  {
    Write<2>(path, dims, values, spacing, origin, direction);
  }
  else
  {
    Write<3>(path, dims, values, spacing, origin, direction);
  }
}

} // namespace fctest
