// The turbulent branched slot's flow field, checked where a reference exists: the periodic
// channel of cfd::run_turbulent_channel (1D in y, KEpsilon; the slot's main channel before the
// branch is this flow, docs/turbulence.md "Open faces") at
//   1. Re_tau 178.12 against the DNS of Moser, Kim & Mansour (1999, chan180.means,
//      tests/cfd/data/mkm1999/), standard and scalable wall functions, from the first cell in
//      the log layer (4-8 cells across) down to the slot's own resolution (40 cells across W1
//      at 4 cells per diameter, 80 at 8);
//   2. the slot's own Reynolds numbers, Re_s 4000 and 8000 (6.9: Re_b = U_b W1 / nu = 2000 and
//      4000; nominal Re_tau from Dean's correlation), where no DNS is at hand: u_tau against
//      Dean (1978) and the centre / bulk velocity ratio against the dissertation's "approximately
//      1.2" (6.3.5), with the scalable function (the example's) and with the low-Re
//      Launder-Sharma model integrated to the wall.
// Prints CSV on stdout (two blocks, each with its header line). CPU: ~5 s in all.
//   example_09_turbulent_channel_check > channel.csv
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "proppant/cfd/turbulence/channel.hpp"
#include "proppant/cfd/turbulence/launder_sharma.hpp"
#include "proppant/cfd/validation/channel_dns.hpp"
#include "proppant/io/csv.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {

using Dns = validation::ChannelDnsProfile;

// The channel at the slot's Re_s (6.9): Re_b = Re_s / 2, Re_tau from Dean (Cf = 0.073 Re_b^-1/4).
TurbulentChannelCase slot_case(double re_s, Index cells) {
  const double re_b = 0.5 * re_s, cf = 0.073 * std::pow(re_b, -0.25);
  TurbulentChannelCase c;
  c.friction_reynolds = 0.5 * re_b * std::sqrt(0.5 * cf);
  c.bulk_velocity = re_b / (2.0 * c.friction_reynolds);
  c.cells_across = cells;
  c.cells_along = 1;
  c.end_time = 300.0;
  return c;
}

// U at the cell centre nearest the channel centre over U_b (both in nominal units).
double centre_over_bulk(const TurbulentChannelResult& r, double bulk) {
  return r.u_plus.back() * r.friction_velocity / bulk;
}

}  // namespace

int main() {
  try {
    const Dns dns = Dns::read(std::string(PROPPANT_SOURCE_DIR) + "/tests/cfd/data/mkm1999/chan180_means.csv");
    const double ub = dns.bulk();
    std::printf("# 1. Re_tau 178.12 vs MKM 1999 chan180 (U_b+ %.4f, U_c / U_b %.4f)\n", ub,
                dns.u_plus.back() / ub);
    std::printf(
        "wall_function,cells_across,y1_plus,u_tau,u_plus_error_y30,u_plus_error_y5,u_centre_over_u_b,"
        "steady\n");
    for (const auto kind : {WallFunctionKind::standard, WallFunctionKind::scalable})
      for (const Index n : {4, 6, 8, 12, 16, 24, 40, 60, 80}) {
        TurbulentChannelCase c;
        c.friction_reynolds = 178.12;
        c.bulk_velocity = ub;
        c.cells_across = n;
        c.cells_along = 1;
        c.end_time = 300.0;
        c.closure.wall_function = kind;
        const auto r = run_turbulent_channel(c);
        double e30 = 0.0, e5 = 0.0;
        for (std::size_t i = 0; i < r.y_plus.size(); ++i) {
          const double ref = dns.at(std::clamp(r.y_plus[i], dns.y_plus.front(), dns.y_plus.back()));
          const double e = std::abs(r.u_plus[i] - ref) / ref;
          if (r.y_plus[i] >= 30.0) e30 = std::max(e30, e);
          if (r.y_plus[i] >= 5.0) e5 = std::max(e5, e);
        }
        std::printf("%s,%lld,%.2f,%.5f,%.4f,%.4f,%.4f,%d\n",
                    kind == WallFunctionKind::standard ? "standard" : "scalable", static_cast<long long>(n),
                    r.first_cell_y_plus, r.friction_velocity, e30, e5, centre_over_bulk(r, ub),
                    r.steady ? 1 : 0);
      }
    std::printf("# 2. the slot's Re_s: u_tau over Dean's, centre / bulk (dissertation 6.3.5: about 1.2)\n");
    std::printf("model,re_s,re_tau_dean,cells_across,y1_plus,u_tau_over_dean,u_centre_over_u_b,steady\n");
    for (const double re_s : {4000.0, 8000.0}) {
      for (const Index n : {4, 8, 20, 40, 80}) {
        TurbulentChannelCase c = slot_case(re_s, n);
        c.closure.wall_function = WallFunctionKind::scalable;
        const auto r = run_turbulent_channel(c);
        std::printf("KEpsilon scalable,%g,%.1f,%lld,%.2f,%.4f,%.4f,%d\n", re_s, c.friction_reynolds,
                    static_cast<long long>(n), r.first_cell_y_plus, r.friction_velocity,
                    centre_over_bulk(r, c.bulk_velocity), r.steady ? 1 : 0);
      }
      for (const Index n : {80, 160, 320}) {
        TurbulentChannelCase c = slot_case(re_s, n);
        c.max_time_step = 0.02;
        const auto r = run_turbulent_channel_with(c, LaunderSharmaKEpsilon());
        std::printf("LaunderSharmaKEpsilon,%g,%.1f,%lld,%.2f,%.4f,%.4f,%d\n", re_s, c.friction_reynolds,
                    static_cast<long long>(n), r.first_cell_y_plus, r.friction_velocity,
                    centre_over_bulk(r, c.bulk_velocity), r.steady ? 1 : 0);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
