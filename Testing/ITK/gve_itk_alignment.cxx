// SPDX-License-Identifier: BSD-3-Clause
// An independent judge of where a label map lands: ITK's NRRD and MetaImage
// readers (the code 3D Slicer reads files with) place the source volume and
// the label map in the world, and each label voxel is looked up in the
// source at its physical point. Prints, per label map, the Dice overlap of
// the labels that fall mostly inside the source's bright voxels with those
// voxels, and both geometries.
//
//   gve-itk-alignment SOURCE THRESHOLD LABELMAP...
#include "itkImage.h"
#include "itkImageFileReader.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkMetaImageIOFactory.h"
#include "itkNrrdImageIOFactory.h"

#include <cstdlib>
#include <iostream>
#include <map>

using Source = itk::Image<float, 3>;
using Labels = itk::Image<short, 3>;

template<typename Image>
typename Image::Pointer read(const char* path)
{
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetFileName(path);
  reader->Update();
  return reader->GetOutput();
}

template<typename Image>
void describe(const char* what, const Image* image)
{
  const auto size = image->GetLargestPossibleRegion().GetSize();
  std::cout << what << " size " << size[0] << " " << size[1] << " " << size[2] << " origin "
            << image->GetOrigin() << " spacing " << image->GetSpacing() << " direction";
  for (unsigned r = 0; r < 3; ++r)
  {
    for (unsigned c = 0; c < 3; ++c)
    {
      std::cout << " " << image->GetDirection()[r][c];
    }
  }
  std::cout << "\n";
}

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: gve-itk-alignment SOURCE THRESHOLD LABELMAP...\n";
    return 2;
  }
  itk::NrrdImageIOFactory::RegisterOneFactory();
  itk::MetaImageIOFactory::RegisterOneFactory();
  try
  {
    const Source::Pointer source = read<Source>(argv[1]);
    const double threshold = std::atof(argv[2]);
    describe("source", source.GetPointer());
    std::size_t bright = 0;

    itk::ImageRegionConstIteratorWithIndex<Source> s(source, source->GetLargestPossibleRegion());
    for (; !s.IsAtEnd(); ++s)
    {
      bright += s.Get() > threshold ? 1 : 0;
    }
    for (int a = 3; a < argc; ++a)
    {
      const Labels::Pointer labels = read<Labels>(argv[a]);
      describe("labels", labels.GetPointer());
      // Per label: its voxels, and those whose point lies on a bright voxel.
      std::map<short, std::pair<std::size_t, std::size_t>> counts;
      itk::ImageRegionConstIteratorWithIndex<Labels> l(labels, labels->GetLargestPossibleRegion());
      for (; !l.IsAtEnd(); ++l)
      {
        if (l.Get() <= 0)
        {
          continue;
        }
        Source::PointType point;
        labels->TransformIndexToPhysicalPoint(l.GetIndex(), point);
        Source::IndexType index;
        const bool inside = source->TransformPhysicalPointToIndex(point, index);
        auto& c = counts[l.Get()];
        ++c.first;
        c.second += inside && source->GetPixel(index) > threshold ? 1 : 0;
      }
      std::size_t selected = 0, overlap = 0;
      for (const auto& [label, c] : counts)
      {
        std::cout << "label " << label << ": " << c.first << " voxels, " << c.second
                  << " on bright ones\n";
        if (2 * c.second > c.first)
        {
          selected += c.first;
          overlap += c.second;
        }
      }
      std::cout << "bright voxels " << bright << "\n";
      const double dice = bright + selected ? 2.0 * overlap / double(bright + selected) : 0.0;
      std::cout << "dice " << dice << " " << argv[a] << "\n";
    }
  }
  catch (const itk::ExceptionObject& e)
  {
    std::cerr << "ITK: " << e.GetDescription() << "\n";
    return 1;
  }
  return 0;
}
