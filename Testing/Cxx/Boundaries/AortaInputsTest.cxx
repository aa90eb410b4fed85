// The real aorta in every form: the closed surface, the open-ended surface
// and the labelmap each give exactly its three ends, the widest (the inlet)
// at the top: largest y in VMTK's RAS files, smallest y in the labelmap's LPS.
#include "TestingMacros.h"
#include "VesselInput.h"

int main()
{
  const std::string closed = fctest::SharedDataFile("vmtk/aorta-surface.vtp");
  const std::string open = fctest::SharedDataFile("vmtk/aorta-surface-open-ends.stl");
  const std::string labelmap = fctest::SharedDataFile("vmtk/aorta-segmentation.nrrd");
  FC_REQUIRE_SHARED_DATA(closed);
  FC_REQUIRE_SHARED_DATA(open);
  FC_REQUIRE_SHARED_DATA(labelmap);
  // The ends VMTK's test uses, in the files' RAS coordinates.
  const Eigen::Vector3d inlet(221.48, 181.08, 22.50), outlet1(235.55, 98.44, 30.27), outlet2(209.18, 100.82, 33.00);
  const Eigen::Vector3d toLps(-1, -1, 1);

  fc::VesselInputOptions automatic;
  automatic.AutoEndpoints = true;
  for (const std::string& path : { closed, open, labelmap })
  {
    const fc::VesselInput input = fc::ReadVesselInput(path, automatic);
    for (const std::string& note : input.Notes)
    {
      std::printf("%s: %s\n", path.c_str(), note.c_str());
    }
    FC_CHECK(input.Endpoints.size() == 3);
    const Eigen::Vector3d flip = input.FromLabelmap ? toLps : Eigen::Vector3d::Ones();
    // Within 6 mm (about a radius) of the ends VMTK's test uses.
    FC_CHECK((input.Endpoints[0] - inlet.cwiseProduct(flip)).norm() < 6);
    const double o1 = std::min((input.Endpoints[1] - outlet1.cwiseProduct(flip)).norm(), (input.Endpoints[2] - outlet1.cwiseProduct(flip)).norm());
    const double o2 = std::min((input.Endpoints[1] - outlet2.cwiseProduct(flip)).norm(), (input.Endpoints[2] - outlet2.cwiseProduct(flip)).norm());
    FC_CHECK(o1 < 6 && o2 < 6);
  }
  return EXIT_SUCCESS;
}
