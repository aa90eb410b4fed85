#include "ItkVolumeReader.h"
#include "Errors.h"

#include <itkImageFileReader.h>
#include <itkImageIOBase.h>
#include <itkImageIOFactory.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIOFactory.h>
#include <itkNiftiImageIOFactory.h>
#include <itkNrrdImageIOFactory.h>
#include <itkObjectFactoryBase.h>
#include <itkVectorImage.h>

#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <mutex>
#include <new>

namespace fc {

namespace {
// A Slicer extension build defines ITK_NO_IO_FACTORY_REGISTER_MANAGER, so the
// image IOs are not registered by including ITK's headers: register the three
// formats read here ourselves, once, unless something already did.
template <class Factory>
void RegisterOnce()
{
  for (itk::ObjectFactoryBase* factory : itk::ObjectFactoryBase::GetRegisteredFactories())
  {
    if (dynamic_cast<Factory*>(factory))
    {
      return;
    }
  }
  Factory::RegisterOneFactory();
}

} // namespace

void RegisterImageIOFactories()
{
  static std::once_flag once;
  std::call_once(once, [] {
    RegisterOnce<itk::NrrdImageIOFactory>();
    RegisterOnce<itk::NiftiImageIOFactory>();
    RegisterOnce<itk::MetaImageIOFactory>();
  });
}

namespace {

// The IO that reads path, its header read. ITK's warnings would go to the
// console; errors still come as exceptions.
itk::ImageIOBase::Pointer OpenImage(const std::string& path)
{
  itk::Object::GlobalWarningDisplayOff();
  RegisterImageIOFactories();
  itk::ImageIOBase::Pointer io = itk::ImageIOFactory::CreateImageIO(path.c_str(), itk::ImageIOFactory::IOFileModeEnum::ReadMode);
  if (!io)
  {
    throw InputError(path + ": not a readable image (NRRD, NIfTI or MetaImage)");
  }
  io->SetFileName(path);
  io->ReadImageInformation();
  return io;
}

} // namespace

std::map<std::string, std::string> ReadImageHeaderFields(const std::string& path)
{
  std::map<std::string, std::string> fields;
  try
  {
    const itk::ImageIOBase::Pointer io = OpenImage(path);
    const itk::MetaDataDictionary& dictionary = io->GetMetaDataDictionary();
    for (const std::string& key : dictionary.GetKeys())
    {
      std::string value;
      if (itk::ExposeMetaData<std::string>(dictionary, key, value))
      {
        fields[key] = value;
      }
    }
  }
  catch (const itk::ExceptionObject& error)
  {
    throw InputError(path + ": cannot read the image header: " + std::string(error.GetDescription()));
  }
  return fields;
}

ItkVolume ReadItkVolume(const std::string& path, int layer)
{
  using ImageType = itk::VectorImage<float, 3>;
  ImageType::Pointer image;
  try
  {
    itk::ImageIOBase::Pointer io = OpenImage(path);
    const unsigned int dimension = io->GetNumberOfDimensions();
    unsigned int spatial = 0;
    for (unsigned int d = 0; d < dimension; ++d)
    {
      spatial += io->GetDimensions(d) > 1 ? 1 : 0;
    }
    if (dimension < 3 || spatial < 3)
    {
      throw InputError(path + ": a " + std::to_string(std::min(dimension, spatial)) + "-D image; a 3-D labelmap or volume is needed");
    }
    if (dimension > 3)
    {
      throw InputError(path + ": a " + std::to_string(dimension) + "-D image; a 3-D labelmap or volume is needed");
    }
    auto reader = itk::ImageFileReader<ImageType>::New();
    reader->SetFileName(path);
    reader->SetImageIO(io);
    reader->Update();
    image = reader->GetOutput();
  }
  catch (const itk::ExceptionObject& error)
  {
    throw InputError(path + ": cannot read the image: " + std::string(error.GetDescription()));
  }
  catch (const std::bad_alloc&)
  {
    throw InputError(path + ": the image is too large to read");
  }

  ItkVolume volume;
  const auto size = image->GetLargestPossibleRegion().GetSize();
  volume.Layers = image->GetNumberOfComponentsPerPixel();
  if (layer < 0 || static_cast<unsigned int>(layer) >= volume.Layers)
  {
    throw InputError(path + ": layer " + std::to_string(layer) + " is absent (the file has " + std::to_string(volume.Layers) + ")");
  }
  for (int r = 0; r < 3; ++r)
  {
    volume.Origin[r] = image->GetOrigin()[r];
    volume.Spacing[r] = image->GetSpacing()[r];
    for (int c = 0; c < 3; ++c)
    {
      volume.Direction[3 * r + c] = image->GetDirection()[r][c];
    }
  }
  volume.Values = vtkSmartPointer<vtkImageData>::New();
  volume.Values->SetDimensions(static_cast<int>(size[0]), static_cast<int>(size[1]), static_cast<int>(size[2]));
  vtkNew<vtkFloatArray> array;
  const vtkIdType count = static_cast<vtkIdType>(size[0] * size[1] * size[2]);
  array->SetNumberOfValues(count);
  const float* buffer = image->GetBufferPointer();
  const size_t stride = volume.Layers;
  for (vtkIdType v = 0; v < count; ++v)
  {
    array->SetValue(v, buffer[static_cast<size_t>(v) * stride + layer]);
  }
  volume.Values->GetPointData()->SetScalars(array);
  return volume;
}

} // namespace fc
