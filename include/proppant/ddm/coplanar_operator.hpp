#pragma once
/// \file
/// Coplanar operator: a uniform nx x ny grid of equal rectangular elements (2a x 2b) in one
/// plane, the elasticity operator of a planar fracture (chapter 7; reused by the fracture-scale
/// simulator of chapter 5).
///
/// On the element plane (x3 = 0) the stresses (7.2) decouple: the opening D3 induces only
/// sigma_33 = G/(4 pi (1-nu)) I_33 D3, the ride components only the shear tractions
///   sigma_13 = G/(4 pi (1-nu)) [(I33 + nu I22) D1 - nu I12 D2],
///   sigma_23 = G/(4 pi (1-nu)) [-nu I12 D1 + (I33 + nu I11) D2].
/// Each kernel depends only on the offset between elements, so every block is (two-level)
/// Toeplitz; the product is a linear convolution evaluated with FFTW on a zero-padded grid of at
/// least (2nx - 1) x (2ny - 1) (circulant embedding, lengths with factors 2, 3, 5, 7 only) in
/// O(N log N). Dense and FFT products agree to round-off.
/// Element index: i + nx j (x fastest, as core::Field3). Units: a, b [m]; tractions [Pa].
///
/// Threads. The kernels (spectral and real-space) and the FFTW plans are immutable and shared by
/// all copies of an operator; each copy owns its own work buffers. So: copy the operator once per
/// thread (cheap: two spectra and one real array are allocated, nothing is recomputed), or keep
/// one operator and pass each thread its own Workspace to the overloads that take one. One
/// instance used from two threads through the workspace-less overloads is a data race.
/// Constructing operators (FFTW planning) must not run concurrently with other FFTW planning.
///
/// Kernel entries. entries(dx, dy) returns the five real-space influence coefficients for a
/// receiver offset (dx, dy) elements from the source, for Jacobians and near-field
/// preconditioners (CoplanarTilePreconditioner below).

#include <algorithm>
#include <array>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/memory.hpp"
#include "proppant/core/solvers/masked_operator.hpp"
#include "proppant/core/types.hpp"
#include "proppant/ddm/detail/fftw_plan.hpp"
#include "proppant/ddm/elastic_medium.hpp"
#include "proppant/ddm/element_kernel.hpp"
#include "proppant/ddm/rectangular_element.hpp"

namespace proppant::ddm {

/// A uniform grid of elements in the plane x3 = 0 of the frame (e1 = X, e2 = Y), lower-left
/// corner at `origin`.
struct CoplanarGrid {
  Index nx = 1;                ///< elements along e1 [-]
  Index ny = 1;                ///< elements along e2 [-]
  double half_length = 0.5;    ///< a, element half-extent along e1 [m]
  double half_height = 0.5;    ///< b, element half-extent along e2 [m]
  Vec3 origin = Vec3::Zero();  ///< corner of element (0, 0) [m]

  Index size() const { return nx * ny; }
  Vec3 centre(Index i, Index j) const {
    return origin + Vec3((2 * i + 1) * half_length, (2 * j + 1) * half_height, 0.0);
  }
  void validate() const {
    require_in_range("CoplanarGrid", "nx", static_cast<double>(nx), 1, 1e7);
    require_in_range("CoplanarGrid", "ny", static_cast<double>(ny), 1, 1e7);
    require_positive("CoplanarGrid", "half_length", half_length);
    require_positive("CoplanarGrid", "half_height", half_height);
  }
  /// The grid as a list of general elements (for the dense assembly).
  std::vector<RectangularElement> elements() const {
    validate();
    std::vector<RectangularElement> out;
    out.reserve(static_cast<std::size_t>(size()));
    for (Index j = 0; j < ny; ++j)
      for (Index i = 0; i < nx; ++i)
        out.push_back(
            RectangularElement::make(centre(i, j), Vec3::UnitX(), Vec3::UnitY(), half_length, half_height));
    return out;
  }
};

/// The five influence coefficients between two elements of a coplanar grid [Pa/m].
struct CoplanarKernelEntries {
  double s33_from_d3 = 0;  ///< sigma_33 per unit D3
  double s13_from_d1 = 0;  ///< sigma_13 per unit D1
  double s13_from_d2 = 0;  ///< sigma_13 per unit D2
  double s23_from_d1 = 0;  ///< sigma_23 per unit D1
  double s23_from_d2 = 0;  ///< sigma_23 per unit D2
};

/// FFT-applied influence operator of a CoplanarGrid (copyable; see the file comment on threads).
class CoplanarOperator {
 public:
  /// Scratch arrays of one product: one real array and three spectra. One per thread.
  class Workspace {
   public:
    Workspace() = default;

   private:
    friend class CoplanarOperator;
    detail::FftwBuffer<double> real_;
    detail::FftwBuffer<fftw_complex> spec_;
    std::array<detail::FftwBuffer<fftw_complex>, 2> work_;
  };

  CoplanarOperator(const CoplanarGrid& grid, const ElasticMedium& medium) {
    grid.validate();
    auto s = std::make_shared<Shared>();
    s->grid = grid;
    s->px = fft_size(2 * grid.nx - 1);
    s->py = fft_size(2 * grid.ny - 1);
    s->kx = 2 * grid.nx - 1;
    s->ky = 2 * grid.ny - 1;
    const std::size_t nreal = static_cast<std::size_t>(s->px * s->py);
    const std::size_t ncplx = static_cast<std::size_t>(s->py * (s->px / 2 + 1));
    const std::size_t nkern = static_cast<std::size_t>(s->kx * s->ky);
    require_memory("CoplanarOperator",
                   "a " + std::to_string(grid.nx) + " x " + std::to_string(grid.ny) + " grid",
                   static_cast<double>(5 * ncplx * 16 + 5 * nkern * 8 + 2 * (nreal * 8 + 3 * ncplx * 16)));
    for (auto& k : s->spectral) k = detail::FftwBuffer<fftw_complex>(ncplx);
    for (auto& k : s->real_space) k.assign(nkern, 0.0);
    Workspace ws = make_workspace(*s);
    s->plan = detail::FftwPlan2d(static_cast<int>(s->py), static_cast<int>(s->px), ws.real_.data(),
                                 ws.spec_.data());
    // Kernels on the circulant embedding: offset d stored at d mod (2n); the middle row stays 0.
    std::array<std::vector<double>, 5> k;
    for (auto& v : k) v.assign(nreal, 0.0);
    const double a = grid.half_length, b = grid.half_height;
    for (Index dy = -(grid.ny - 1); dy <= grid.ny - 1; ++dy) {
      for (Index dx = -(grid.nx - 1); dx <= grid.nx - 1; ++dx) {
        const UnitStresses u = element_unit_stresses(Vec3(2 * a * dx, 2 * b * dy, 0.0), a, b, medium);
        const Index ix = dx < 0 ? dx + s->px : dx, iy = dy < 0 ? dy + s->py : dy;
        const std::size_t at = static_cast<std::size_t>(ix + s->px * iy);
        const std::array<double, 5> c = {u[2](2, 2), u[0](0, 2), u[1](0, 2), u[0](1, 2), u[1](1, 2)};
        const std::size_t kat = static_cast<std::size_t>((dx + grid.nx - 1) + s->kx * (dy + grid.ny - 1));
        for (std::size_t m = 0; m < 5; ++m) {
          k[m][at] = c[m];
          s->real_space[m][kat] = c[m];
        }
        if (dx == 0 && dy == 0) s->self = Vec3(u[0](0, 2), u[1](1, 2), u[2](2, 2));
      }
    }
    for (std::size_t c = 0; c < 5; ++c) {
      for (std::size_t i = 0; i < nreal; ++i) ws.real_[i] = k[c][i] / double(nreal);
      s->plan.forward(ws.real_.data(), s->spectral[c].data());
    }
    shared_ = std::move(s);
    own_ = std::move(ws);
  }

  /// A copy shares kernels and plans and gets its own work buffers.
  CoplanarOperator(const CoplanarOperator& other) : shared_(other.shared_), own_(make_workspace(*shared_)) {}
  CoplanarOperator& operator=(const CoplanarOperator& other) {
    if (this != &other) {
      shared_ = other.shared_;
      own_ = make_workspace(*shared_);
    }
    return *this;
  }
  CoplanarOperator(CoplanarOperator&&) noexcept = default;
  CoplanarOperator& operator=(CoplanarOperator&&) noexcept = default;

  /// The embedding length of an axis: the smallest even n >= m whose prime factors are 2, 3, 5,
  /// 7 (a linear convolution of offsets -(N-1)..(N-1) needs m = 2N - 1; FFTW is fast on such
  /// lengths and slow on large primes: for N = 41, 82 = 2 x 41 costs 5x more than 84 here).
  static Index fft_size(Index m) {
    for (Index n = std::max<Index>(m + (m % 2), 2);; n += 2) {
      Index r = n;
      for (Index f : {2, 3, 5, 7})
        while (r % f == 0) r /= f;
      if (r == 1) return n;
    }
  }

  /// Fresh scratch arrays for the overloads that take a Workspace (one per thread).
  Workspace workspace() const { return make_workspace(*shared_); }

  const CoplanarGrid& grid() const { return shared_->grid; }
  /// Self-influence (sigma_13 <- D1, sigma_23 <- D2, sigma_33 <- D3) of one element [Pa/m].
  const Vec3& self_influence() const { return shared_->self; }

  /// Influence coefficients for a receiver (dx, dy) elements away from the source
  /// (|dx| < nx, |dy| < ny; zero beyond, where the grid has no such pair).
  CoplanarKernelEntries entries(Index dx, Index dy) const {
    const Shared& s = *shared_;
    if (dx <= -s.grid.nx || dx >= s.grid.nx || dy <= -s.grid.ny || dy >= s.grid.ny) return {};
    const std::size_t at = static_cast<std::size_t>((dx + s.grid.nx - 1) + s.kx * (dy + s.grid.ny - 1));
    return {s.real_space[0][at], s.real_space[1][at], s.real_space[2][at], s.real_space[3][at],
            s.real_space[4][at]};
  }
  /// sigma_33 per unit D3 for a receiver (dx, dy) elements away from the source [Pa/m].
  double opening_entry(Index dx, Index dy) const {
    const Shared& s = *shared_;
    if (dx <= -s.grid.nx || dx >= s.grid.nx || dy <= -s.grid.ny || dy >= s.grid.ny) return 0.0;
    return s.real_space[0][static_cast<std::size_t>((dx + s.grid.nx - 1) + s.kx * (dy + s.grid.ny - 1))];
  }

  /// t3 = K33 d3: normal traction from openings (size nx ny each).
  void apply_opening(const VecX& d3, VecX& t3) const { apply_opening(d3, t3, own_); }
  void apply_opening(const VecX& d3, VecX& t3, Workspace& ws) const {
    forward(d3, 0, ws);
    multiply_backward({0}, {0}, t3, ws);
  }

  /// (t1, t2) from (d1, d2): the shear (ride) blocks.
  void apply_shear(const VecX& d1, const VecX& d2, VecX& t1, VecX& t2) const {
    apply_shear(d1, d2, t1, t2, own_);
  }
  void apply_shear(const VecX& d1, const VecX& d2, VecX& t1, VecX& t2, Workspace& ws) const {
    forward(d1, 0, ws);
    forward(d2, 1, ws);
    multiply_backward({1, 2}, {0, 1}, t1, ws);
    multiply_backward({3, 4}, {0, 1}, t2, ws);
  }

  /// Full product with the interleaved ordering of assemble_influence_matrix:
  /// D = (D1, D2, D3) per element, t = (t1, t2, t3) per element.
  void apply(const VecX& D, VecX& t) const { apply(D, t, own_); }
  void apply(const VecX& D, VecX& t, Workspace& ws) const {
    const Index n = grid().size();
    VecX d1(n), d2(n), d3(n), t1, t2, t3;
    for (Index i = 0; i < n; ++i) {
      d1[i] = D[3 * i];
      d2[i] = D[3 * i + 1];
      d3[i] = D[3 * i + 2];
    }
    apply_shear(d1, d2, t1, t2, ws);
    apply_opening(d3, t3, ws);
    t.resize(3 * n);
    for (Index i = 0; i < n; ++i) {
      t[3 * i] = t1[i];
      t[3 * i + 1] = t2[i];
      t[3 * i + 2] = t3[i];
    }
  }
  Index size() const { return 3 * grid().size(); }

 private:
  struct Shared {
    CoplanarGrid grid;
    Index px = 0, py = 0;  // embedding grid
    Index kx = 0, ky = 0;  // real-space kernel table (2n - 1 offsets per axis)
    Vec3 self = Vec3::Zero();
    std::array<detail::FftwBuffer<fftw_complex>, 5> spectral;
    std::array<std::vector<double>, 5> real_space;
    detail::FftwPlan2d plan;
  };

  static Workspace make_workspace(const Shared& s) {
    const std::size_t nreal = static_cast<std::size_t>(s.px * s.py);
    const std::size_t ncplx = static_cast<std::size_t>(s.py * (s.px / 2 + 1));
    Workspace ws;
    ws.real_ = detail::FftwBuffer<double>(nreal);
    ws.spec_ = detail::FftwBuffer<fftw_complex>(ncplx);
    for (auto& w : ws.work_) w = detail::FftwBuffer<fftw_complex>(ncplx);
    return ws;
  }

  void forward(const VecX& v, std::size_t slot, Workspace& ws) const {
    const Shared& s = *shared_;
    const std::size_t nreal = ws.real_.size();
    std::fill(ws.real_.data(), ws.real_.data() + nreal, 0.0);
    for (Index j = 0; j < s.grid.ny; ++j)
      for (Index i = 0; i < s.grid.nx; ++i)
        ws.real_[static_cast<std::size_t>(i + s.px * j)] = v[i + s.grid.nx * j];
    s.plan.forward(ws.real_.data(), ws.work_[slot].data());
  }
  // out = IFFT( sum_c kernel[c] * work[slot_c] ).
  void multiply_backward(std::initializer_list<int> kernels, std::initializer_list<int> slots, VecX& out,
                         Workspace& ws) const {
    const Shared& s = *shared_;
    const std::size_t nc = ws.spec_.size();
    for (std::size_t i = 0; i < nc; ++i) ws.spec_[i][0] = ws.spec_[i][1] = 0.0;
    auto in = slots.begin();
    for (int c : kernels) {
      const auto& K = s.spectral[static_cast<std::size_t>(c)];
      const auto& X = ws.work_[static_cast<std::size_t>(*in)];
      for (std::size_t i = 0; i < nc; ++i) {
        ws.spec_[i][0] += K[i][0] * X[i][0] - K[i][1] * X[i][1];
        ws.spec_[i][1] += K[i][0] * X[i][1] + K[i][1] * X[i][0];
      }
      ++in;
    }
    s.plan.backward(ws.spec_.data(), ws.real_.data());
    out.resize(s.grid.size());
    for (Index j = 0; j < s.grid.ny; ++j)
      for (Index i = 0; i < s.grid.nx; ++i)
        out[i + s.grid.nx * j] = ws.real_[static_cast<std::size_t>(i + s.px * j)];
  }

  std::shared_ptr<const Shared> shared_;
  mutable Workspace own_;  // the scratch of the workspace-less overloads (this instance only)
};

/// The opening block restricted to the active elements of a footprint (inactive elements carry
/// D3 = 0 and their rows are the identity), as a LinearOperator of size nx ny: the system of a
/// planar fracture of any shape (a penny-shaped crack, a fracture-simulator footprint).
struct CoplanarOpeningSystem {
  /// The opening-opening block t3 = C d3 of the whole grid, as a LinearOperator.
  struct OpeningBlock {
    const CoplanarOperator* op;
    Index size() const { return op->grid().size(); }
    void apply(const VecX& d3, VecX& t3) const { op->apply_opening(d3, t3); }
  };

  const CoplanarOperator* op;
  std::vector<char> active;  ///< 1: element in the fracture, 0: intact rock (size nx ny)

  Index size() const { return op->grid().size(); }
  void apply(const VecX& d3, VecX& t3) const {
    const OpeningBlock block{op};
    MaskedOperator<OpeningBlock>{&block, &active}.apply(d3, t3);
  }
  /// Jacobi preconditioner: the constant self-influence on active rows, 1 elsewhere.
  VecX diagonal() const {
    VecX d(size());
    for (Index i = 0; i < d.size(); ++i)
      d[i] = active[static_cast<std::size_t>(i)] ? op->self_influence()[2] : 1.0;
    return d;
  }
};

/// Block-Jacobi preconditioner of a CoplanarOpeningSystem: the grid is cut into tile x tile
/// patches; the active elements of each patch are coupled through their exact kernel entries
/// (CoplanarOperator::entries), and each dense block is LU-factorised once. Inactive rows are
/// the identity, as in the system. With tile = 1 this is the Jacobi preconditioner. The
/// iteration counts it saves are measured in bench/ddm_coplanar.bench.cpp (docs/performance.md).
class CoplanarTilePreconditioner {
 public:
  static constexpr const char* name() { return "coplanar tile block Jacobi"; }

  CoplanarTilePreconditioner(const CoplanarOpeningSystem& system, Index tile) {
    require_in_range("CoplanarTilePreconditioner", "tile", static_cast<double>(tile), 1, 64);
    const CoplanarGrid& g = system.op->grid();
    n_ = g.size();
    for (Index tj = 0; tj < g.ny; tj += tile) {
      for (Index ti = 0; ti < g.nx; ti += tile) {
        Block b;
        for (Index j = tj; j < std::min(tj + tile, g.ny); ++j)
          for (Index i = ti; i < std::min(ti + tile, g.nx); ++i)
            if (system.active[static_cast<std::size_t>(i + g.nx * j)]) b.cells.push_back(i + g.nx * j);
        if (b.cells.empty()) continue;
        const Index m = static_cast<Index>(b.cells.size());
        MatX A(m, m);
        for (Index r = 0; r < m; ++r) {
          const Index ir = b.cells[static_cast<std::size_t>(r)] % g.nx,
                      jr = b.cells[static_cast<std::size_t>(r)] / g.nx;
          for (Index c = 0; c < m; ++c) {
            const Index ic = b.cells[static_cast<std::size_t>(c)] % g.nx,
                        jc = b.cells[static_cast<std::size_t>(c)] / g.nx;
            A(r, c) = system.op->opening_entry(ir - ic, jr - jc);
          }
        }
        b.lu = Eigen::PartialPivLU<MatX>(A);
        blocks_.push_back(std::move(b));
      }
    }
  }

  void apply_inverse(const VecX& r, VecX& z) const {
    z = r;  // identity on the inactive rows
    VecX rb, zb;
    for (const Block& b : blocks_) {
      rb.resize(static_cast<Index>(b.cells.size()));
      for (std::size_t k = 0; k < b.cells.size(); ++k) rb[static_cast<Index>(k)] = r[b.cells[k]];
      zb = b.lu.solve(rb);
      for (std::size_t k = 0; k < b.cells.size(); ++k) z[b.cells[k]] = zb[static_cast<Index>(k)];
    }
  }

 private:
  struct Block {
    std::vector<Index> cells;
    Eigen::PartialPivLU<MatX> lu;
  };
  Index n_ = 0;
  std::vector<Block> blocks_;
};

}  // namespace proppant::ddm
