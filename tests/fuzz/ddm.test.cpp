// Fuzz: invalid DDM parameter sets (elastic medium, remote stress, the Figure 7.3 geometry, the
// general network builder's fractures and mesh, Coulomb contact) are rejected with a
// proppant::Error naming the parameter.
#include <limits>

#include "param_fuzz.hpp"
#include "proppant/ddm.hpp"

using proppant::testing::ParamFuzz;
using namespace proppant;
using namespace proppant::ddm;

namespace {
constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_v = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("Fuzz: invalid ElasticMedium constants are rejected, naming the parameter", "[fuzz][ddm]") {
  struct Medium {
    double shear_modulus = 1.06e10;
    double poisson_ratio = 0.25;
  };
  ParamFuzz<Medium> fuzz("ElasticMedium", {});
  fuzz.positive("shear_modulus", &Medium::shear_modulus)
      .in_range("poisson_ratio", &Medium::poisson_ratio, -1.0, 0.5)
      .invalid_values("poisson_ratio", &Medium::poisson_ratio, {-1.0, 0.5});
  fuzz.run([](const Medium& m) { (void)ElasticMedium(m.shear_modulus, m.poisson_ratio); });
}

TEST_CASE("Fuzz: invalid remote stresses are rejected, naming the parameter", "[fuzz][ddm]") {
  ParamFuzz<RemoteStress> fuzz("RemoteStress", {});
  fuzz.non_negative("sigma_hmin", &RemoteStress::sigma_hmin)
      .non_negative("sigma_Hmax", &RemoteStress::sigma_Hmax)
      .non_negative("sigma_v", &RemoteStress::sigma_v);
  fuzz.run([](const RemoteStress& r) { (void)r.tensor(); });

  struct Principal {
    double s1 = 2e7, s2 = 1.4e7, s3 = 1.38e7, azimuth_deg = 30;
  };
  ParamFuzz<Principal> tensor("RemoteStressTensor", {});
  for (auto [name, field] :
       {std::pair{"s1", &Principal::s1}, std::pair{"s2", &Principal::s2}, std::pair{"s3", &Principal::s3},
        std::pair{"azimuth_deg", &Principal::azimuth_deg}})
    tensor.invalid_values(name, field, {nan_v, inf_v, -inf_v});
  tensor.run([](const Principal& p) {
    const double a = p.azimuth_deg * pi / 180;
    Mat3 axes;
    axes << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    // A non-finite azimuth gives NaN axes: they must be rejected as such, not pass through.
    if (!std::isfinite(p.azimuth_deg)) (void)RemoteStressTensor::rotated(RemoteStress{}, p.azimuth_deg);
    (void)RemoteStressTensor::from_principal(p.s1, p.s2, p.s3, axes).tensor();
  });
}

TEST_CASE("Fuzz: invalid Figure 7.3 geometries are rejected, naming the parameter", "[fuzz][ddm]") {
  using P = NaturalFractureCrossing::Params;
  P valid;
  valid.natural_height = 30.48;  // so that natural_offset has a range [0, 30.48]
  valid.element_size = valid.hydraulic_height / 4;
  ParamFuzz<P> fuzz("NaturalFractureCrossing", valid);
  fuzz.positive("hydraulic_length_1", &P::hydraulic_length_1)
      .positive("hydraulic_length_2", &P::hydraulic_length_2)
      .positive("hydraulic_height", &P::hydraulic_height)
      .positive("natural_length", &P::natural_length)
      .in_range("natural_height", &P::natural_height, 0.0, 60.96)
      .invalid_values("natural_height", &P::natural_height, {0.0})
      .in_range("natural_offset", &P::natural_offset, 0.0, 30.48)
      .in_range("angle_deg", &P::angle_deg, 0.0, 180.0)
      .invalid_values("angle_deg", &P::angle_deg, {0.0, 180.0})
      .positive("element_size", &P::element_size)
      .invalid_values("element_size", &P::element_size, {1e-9});  // 1e10 elements per edge
  fuzz.run([](const P& p) { (void)NaturalFractureCrossing::build(p); });
}

TEST_CASE("Fuzz: invalid fractures and meshes of the general builder are rejected, naming the parameter",
          "[fuzz][ddm]") {
  struct Fracture {
    double strike_deg = 60, dip_deg = 70, length = 20, height = 10, element_size = 2.5, cut = 1.0;
  };
  ParamFuzz<Fracture> fuzz("build_fracture_network", {});
  fuzz.invalid_values("strike_deg", &Fracture::strike_deg, {nan_v, inf_v, -inf_v})
      .in_range("dip_deg", &Fracture::dip_deg, 0.0, 90.0)
      .positive("length", &Fracture::length)
      .positive("height", &Fracture::height)
      .positive("element_size", &Fracture::element_size)
      .invalid_values("element_size", &Fracture::element_size, {1e-9})
      .invalid_values("length_cuts", &Fracture::cut, {nan_v, inf_v, 10.5, -11.0, 1e300});
  fuzz.run([](const Fracture& f) {
    RectangularFracture hf{
        Vec3(0, 0, 0), Vec3::UnitX(), Vec3::UnitZ(), 40, 10, FractureKind::hydraulic, {}, {}};
    auto nf = RectangularFracture::dipping(Vec3(0, 0, 0), f.strike_deg, f.dip_deg, f.length, f.height);
    nf.length_cuts = {f.cut};
    (void)build_fracture_network({hf, nf}, {f.element_size, true});
  });
}

TEST_CASE("Fuzz: an invalid Coulomb friction coefficient is rejected, naming it", "[fuzz][ddm]") {
  ParamFuzz<CoulombContact> fuzz("CoulombContact", {});
  fuzz.non_negative("mu", &CoulombContact::mu);
  fuzz.run([](const CoulombContact& c) { (void)c.friction_coefficient(); });
}
