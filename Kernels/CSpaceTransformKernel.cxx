// SPDX-License-Identifier: BSD-3-Clause
#include "CSpaceTransformKernel.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define CURVIFLOW_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CURVIFLOW_VECTOR_CLONES
#endif

namespace curviflow
{

namespace
{
constexpr std::uint8_t InvalidNodeMask = NodeBlanked | NodeSanitised;

bool IsValidNode(const StructuredGrid& grid, std::int64_t n)
{
  return !grid.NodeFlags || !(grid.NodeFlags[n] & InvalidNodeMask);
}

bool AllFinite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Two unit vectors completing @p t to an orthonormal frame.
void OrthonormalComplement(const glm::dvec3& t, glm::dvec3& n1, glm::dvec3& n2)
{
  const glm::dvec3 a = glm::abs(t);
  const glm::dvec3 helper = (a.x <= a.y && a.x <= a.z)
    ? glm::dvec3(1, 0, 0)
    : ((a.y <= a.z) ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  n1 = glm::normalize(glm::cross(t, helper));
  n2 = glm::cross(glm::normalize(t), n1);
}
} // namespace

int TexelCount(int nodes, int requested, double factor, bool powerOfTwo)
{
  if (nodes <= 1)
  {
    return 1;
  }
  double t = requested > 0 ? double(requested) : std::round(factor * (nodes - 1)) + 1.0;
  t = std::max(t, 2.0);
  if (powerOfTwo)
  {
    double p = 2.0;
    while (p < t)
    {
      p *= 2.0;
    }
    t = p;
  }
  // Saturate instead of overflowing: the caller's size guard rejects absurd sizes.
  return t > double(std::numeric_limits<int>::max()) ? std::numeric_limits<int>::max() : int(t);
}

namespace
{
/// The ghost of face @p face at the face node @p ijk into @p x; false when there is none.
bool GhostPoint(const StructuredGrid& grid, int face, const int ijk[3], glm::dvec3& x)
{
  const double* g = grid.Ghost[face];
  if (!g)
    return false;
  const double* p = g + 3 * grid.FaceIndex(face / 2, ijk);
  x = glm::dvec3(p[0], p[1], p[2]);
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}
} // namespace

glm::dvec3 AxisDerivative(const StructuredGrid& grid, int i, int j, int k, int axis)
{
  const int n = grid.Dims[axis];
  const bool periodic = grid.Periodic[axis] && n >= 4;
  const int ijk[3] = { i, j, k };
  // Index of the node at +offset along the axis, or -1 when outside or invalid.
  auto neighbour = [&](int offset) -> std::int64_t
  {
    int a = ijk[axis] + offset;
    if (periodic)
    {
      const int period = n - 1; // plane n-1 duplicates plane 0
      a = ((a % period) + period) % period;
    }
    else if (a < 0 || a >= n)
    {
      return -1;
    }
    int c[3] = { i, j, k };
    c[axis] = a;
    const std::int64_t idx = grid.NodeIndex(c[0], c[1], c[2]);
    return IsValidNode(grid, idx) ? idx : -1;
  };
  const glm::dvec3 x0 = grid.Point(grid.NodeIndex(i, j, k));
  const std::int64_t p1 = neighbour(1), m1 = neighbour(-1);
  if (p1 >= 0 && m1 >= 0)
  {
    return 0.5 * (grid.Point(p1) - grid.Point(m1));
  }
  // A face node with a ghost (the neighbouring block's node beyond the face): central.
  glm::dvec3 ghost;
  if (!periodic && ijk[axis] == 0 && p1 >= 0 && GhostPoint(grid, 2 * axis, ijk, ghost))
  {
    return 0.5 * (grid.Point(p1) - ghost);
  }
  if (!periodic && ijk[axis] == n - 1 && m1 >= 0 && GhostPoint(grid, 2 * axis + 1, ijk, ghost))
  {
    return 0.5 * (ghost - grid.Point(m1));
  }
  if (p1 >= 0)
  {
    const std::int64_t p2 = neighbour(2);
    if (p2 >= 0)
    {
      return 0.5 * (-3.0 * x0 + 4.0 * grid.Point(p1) - grid.Point(p2));
    }
    return grid.Point(p1) - x0;
  }
  if (m1 >= 0)
  {
    const std::int64_t m2 = neighbour(-2);
    if (m2 >= 0)
    {
      return 0.5 * (3.0 * x0 - 4.0 * grid.Point(m1) + grid.Point(m2));
    }
    return x0 - grid.Point(m1);
  }
  return glm::dvec3(0.0);
}

glm::dmat3 NodeJacobian(const StructuredGrid& grid, int i, int j, int k)
{
  glm::dmat3 m(0.0);
  int flat[3], nflat = 0, active[3], nactive = 0;
  for (int a = 0; a < 3; ++a)
  {
    if (grid.Dims[a] > 1)
    {
      m[a] = AxisDerivative(grid, i, j, k, a);
      active[nactive++] = a;
    }
    else
    {
      flat[nflat++] = a;
    }
  }
  if (nflat == 1)
  {
    const glm::dvec3& ca = m[active[0]];
    const glm::dvec3& cb = m[active[1]];
    const double la = glm::length(ca), lb = glm::length(cb);
    glm::dvec3 normal = glm::cross(ca, cb);
    const double ln = glm::length(normal);
    normal = (ln > 1e-12 * la * lb && ln > 0.0) ? normal / ln : grid.FlatNormal;
    m[flat[0]] = normal * std::sqrt(la * lb);
  }
  else if (nflat == 2)
  {
    const glm::dvec3& t = m[active[0]];
    const double lt = glm::length(t);
    if (lt > 0.0)
    {
      glm::dvec3 n1, n2;
      OrthonormalComplement(t, n1, n2);
      m[flat[0]] = n1 * lt;
      m[flat[1]] = n2 * lt;
    }
  }
  return m;
}

void SymmetricEigen(const glm::dmat3& a, glm::dvec3& eigenvalues, glm::dmat3& eigenvectors)
{
  double s[3][3];
  double v[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      s[r][c] = 0.5 * (a[c][r] + a[r][c]);
    }
  }
  for (int sweep = 0; sweep < 60; ++sweep)
  {
    const double off = s[0][1] * s[0][1] + s[0][2] * s[0][2] + s[1][2] * s[1][2];
    const double diag = s[0][0] * s[0][0] + s[1][1] * s[1][1] + s[2][2] * s[2][2];
    if (off <= 1e-30 * diag || off == 0.0)
    {
      break;
    }
    for (int p = 0; p < 2; ++p)
    {
      for (int q = p + 1; q < 3; ++q)
      {
        if (s[p][q] == 0.0)
        {
          continue;
        }
        const double theta = (s[q][q] - s[p][p]) / (2.0 * s[p][q]);
        const double t =
          (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), sn = t * c;
        for (int r = 0; r < 3; ++r)
        {
          const double srp = s[r][p], srq = s[r][q];
          s[r][p] = c * srp - sn * srq;
          s[r][q] = sn * srp + c * srq;
        }
        for (int r = 0; r < 3; ++r)
        {
          const double spr = s[p][r], sqr = s[q][r];
          s[p][r] = c * spr - sn * sqr;
          s[q][r] = sn * spr + c * sqr;
        }
        for (int r = 0; r < 3; ++r)
        {
          const double vrp = v[r][p], vrq = v[r][q];
          v[r][p] = c * vrp - sn * vrq;
          v[r][q] = sn * vrp + c * vrq;
        }
      }
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    eigenvalues[c] = s[c][c];
    eigenvectors[c] = glm::dvec3(v[0][c], v[1][c], v[2][c]);
  }
}

namespace
{
/// Cramer's rule for M = (a b c): the adjugate's rows (b x c, c x a, a x b), det M and the
/// reciprocal Frobenius condition number 3 |det| / (|M|_F |adj M|_F), with one division
/// (1 / (det |M|_F |adj M|_F) gives both 1 / det and the condition number). Needs M's entries
/// within 1e+-40 of 1 (products of 6 entries neither overflow nor underflow); otherwise the
/// result may be non-finite, which the callers treat as singular.
struct Cramer
{
  glm::dvec3 BC, CA, AB;
  double Det = 0.0, RCond = 0.0, InvDet = 0.0;

  explicit Cramer(const glm::dmat3& m)
  {
    const glm::dvec3 &a = m[0], &b = m[1], &c = m[2];
    this->BC = glm::cross(b, c);
    this->CA = glm::cross(c, a);
    this->AB = glm::cross(a, b);
    this->Det = glm::dot(a, this->BC);
    const double normM2 = glm::dot(a, a) + glm::dot(b, b) + glm::dot(c, c);
    const double normAdj2 =
      glm::dot(this->BC, this->BC) + glm::dot(this->CA, this->CA) + glm::dot(this->AB, this->AB);
    const double norms = std::sqrt(normM2 * normAdj2);
    const double denom = this->Det * norms;
    const double inv = 1.0 / denom;
    if (denom != 0.0 && std::isfinite(inv))
    {
      this->InvDet = inv * norms;
      // 3 |det| / norms, as 3 |det| (|det| / (|det| norms)).
      this->RCond = std::min(1.0, 3.0 * std::abs(this->Det) * std::abs(this->Det * inv));
    }
  }

  /// M^-1 v.
  glm::dvec3 Solve(const glm::dvec3& v) const
  {
    return glm::dvec3(glm::dot(this->BC, v), glm::dot(this->CA, v), glm::dot(this->AB, v)) *
      this->InvDet;
  }
};
} // namespace

NodeSolution SolveRegularised(const glm::dmat3& mIn, const glm::dvec3& vIn, double tolerance)
{
  NodeSolution sol;
  // Work on M / |M|_F so that grids of any scale (1e-200 .. 1e200) neither under- nor
  // overflow; u = M^-1 v is unchanged by scaling M and v together.
  double scale = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      scale = std::max(scale, std::abs(mIn[c][r]));
    }
  }
  if (!(scale > 0.0) || !std::isfinite(scale))
  {
    sol.Regularised = true;
    return sol;
  }
  const glm::dmat3 m = mIn * (1.0 / scale);
  const glm::dvec3 v = vIn * (1.0 / scale);
  const Cramer cramer(m);
  const double realDet = cramer.Det * scale * scale * scale;
  sol.Det = std::isfinite(realDet) ? realDet : (realDet > 0 ? 1e308 : -1e308);
  sol.RCond = cramer.RCond;
  if (sol.RCond >= tolerance && cramer.Det != 0.0)
  {
    sol.U = cramer.Solve(v);
    if (AllFinite(sol.U))
    {
      return sol;
    }
  }
  // Singular or nearly singular: Tikhonov-regularised pseudo-inverse.
  sol.Regularised = true;
  sol.U = glm::dvec3(0.0);
  glm::dvec3 lambda;
  glm::dmat3 vecs;
  SymmetricEigen(glm::transpose(m) * m, lambda, vecs);
  const double smax2 = std::max({ lambda.x, lambda.y, lambda.z, 0.0 });
  if (!(smax2 > 0.0))
  {
    return sol;
  }
  const double reg2 = tolerance * tolerance * smax2;
  glm::dvec3 u(0.0);
  for (int i = 0; i < 3; ++i)
  {
    const double s2 = std::max(lambda[i], 0.0);
    if (s2 + reg2 > 0.0)
    {
      u += vecs[i] * (glm::dot(m * vecs[i], v) / (s2 + reg2));
    }
  }
  sol.U = AllFinite(u) ? u : glm::dvec3(0.0);
  return sol;
}

namespace
{
/// Whether the central difference along @p axis at index @p a uses its direct neighbours
/// without wrapping (on a periodic axis, plane n-2's +1 neighbour wraps to plane 0).
bool InteriorAlong(const StructuredGrid& grid, int axis, int a)
{
  const int n = grid.Dims[axis];
  return a >= 1 && a <= n - (grid.Periodic[axis] && n >= 4 ? 3 : 2);
}

/// The two neighbours of node @p n at -@p stride and +@p stride are valid (not holes).
bool PairValid(const StructuredGrid& grid, std::int64_t n, std::int64_t stride)
{
  const std::uint8_t* f = grid.NodeFlags;
  return !f || !((f[n - stride] | f[n + stride]) & InvalidNodeMask);
}

/// NodeJacobian of node @p n = (i, j, k) of a grid with no flat axis: AxisDerivative's
/// interior branch inline where it applies, AxisDerivative itself elsewhere.
glm::dmat3 SolidJacobian(
  const StructuredGrid& grid, std::int64_t n, const int ijk[3], const std::int64_t stride[3])
{
  glm::dmat3 m;
  for (int a = 0; a < 3; ++a)
  {
    m[a] = InteriorAlong(grid, a, ijk[a]) && PairValid(grid, n, stride[a])
      ? 0.5 * (grid.Point(n + stride[a]) - grid.Point(n - stride[a]))
      : AxisDerivative(grid, ijk[0], ijk[1], ijk[2], a);
  }
  return m;
}

/// UnitEdges of node @p n = @p ijk into the 9 planes of @p out (plane 3 a + c holds
/// component c of the edge along axis a, one value per node of the grid).
inline void NodeUnitEdges(const StructuredGrid& grid, std::int64_t n, const int ijk[3],
  const std::int64_t stride[3], EdgeReal* out)
{
  const std::int64_t plane = grid.NumberOfNodes();
  const glm::dvec3 x = grid.Point(n);
  for (int a = 0; a < 3; ++a)
  {
    glm::dvec3 e(0.0);
    if (ijk[a] < grid.Dims[a] - 1)
    {
      e = grid.Point(n + stride[a]) - x;
      const double l = glm::length(e);
      e = l > 0.0 ? e * (1.0 / l) : glm::dvec3(0.0);
    }
    EdgeReal* o = out + 3 * a * plane + n;
    o[0] = EdgeReal(e.x);
    o[plane] = EdgeReal(e.y);
    o[2 * plane] = EdgeReal(e.z);
  }
}

/// Largest magnitude of an entry of M for which SolveDirect needs no normalisation: Cramer's
/// products of up to 6 entries stay far from overflow and underflow.
constexpr double DirectScaleLimit = 1e40;

/**
 * SolveRegularised's well-conditioned case without its normalisation, for M whose entries
 * are of magnitude in [1 / DirectScaleLimit, DirectScaleLimit]: the same formulas, unscaled.
 * False when M is outside that range, is ill-conditioned (RCond < @p tolerance) or gives a
 * non-finite u: then SolveRegularised decides.
 */
inline bool SolveDirect(
  const glm::dmat3& m, const glm::dvec3& v, double tolerance, NodeSolution& sol)
{
  double scale = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    scale = std::max({ scale, std::abs(m[c].x), std::abs(m[c].y), std::abs(m[c].z) });
  }
  if (!(scale >= 1.0 / DirectScaleLimit && scale <= DirectScaleLimit))
  {
    return false;
  }
  const Cramer cramer(m);
  if (!(cramer.RCond >= tolerance) || cramer.Det == 0.0)
  {
    return false;
  }
  sol.U = cramer.Solve(v);
  sol.Det = cramer.Det;
  sol.RCond = cramer.RCond;
  sol.Regularised = false;
  return AllFinite(sol.U);
}
} // namespace

CURVIFLOW_VECTOR_CLONES void TransformNodes(const StructuredGrid& grid, const double* velocity,
  double tolerance, std::int64_t begin, std::int64_t end, NodeField& out, EdgeReal* unitEdges)
{
  const int nx = grid.Dims[0], ny = grid.Dims[1];
  const std::int64_t stride[3] = { 1, nx, std::int64_t(nx) * ny };
  const bool solid = grid.NumberOfFlatAxes() == 0;
  // Outputs through restrict pointers: a store of a flag byte may otherwise alias every
  // pointer and size the loop reads, and each would be reloaded after it.
  double* __restrict u = out.U.data();
  double* __restrict det = out.Det.data();
  double* __restrict rcond = out.RCond.data();
  std::uint8_t* __restrict outFlags = out.Flags.data();
  // (i, j, k) of node @p begin, then advanced incrementally (no division per node).
  int ijk[3] = { int(begin % nx), int((begin / nx) % ny), int(begin / stride[2]) };
  for (std::int64_t n = begin; n < end; ++n)
  {
    std::uint8_t flags = grid.NodeFlags ? grid.NodeFlags[n] : 0;
    const glm::dmat3 m =
      solid ? SolidJacobian(grid, n, ijk, stride) : NodeJacobian(grid, ijk[0], ijk[1], ijk[2]);
    if (unitEdges)
    {
      NodeUnitEdges(grid, n, ijk, stride, unitEdges);
    }
    const bool valid = !(flags & InvalidNodeMask);
    const glm::dvec3 v = valid
      ? glm::dvec3(velocity[3 * n], velocity[3 * n + 1], velocity[3 * n + 2])
      : glm::dvec3(0.0);
    NodeSolution sol;
    if (!SolveDirect(m, v, tolerance, sol))
    {
      sol = SolveRegularised(m, v, tolerance);
    }
    if (sol.Regularised)
    {
      flags |= NodeRegularised;
    }
    u[3 * n] = valid ? sol.U.x : 0.0;
    u[3 * n + 1] = valid ? sol.U.y : 0.0;
    u[3 * n + 2] = valid ? sol.U.z : 0.0;
    det[n] = sol.Det;
    rcond[n] = sol.RCond;
    outFlags[n] = flags;
    if (++ijk[0] == nx)
    {
      ijk[0] = 0;
      if (++ijk[1] == ny)
      {
        ijk[1] = 0;
        ++ijk[2];
      }
    }
  }
}

double BoundingBoxDiagonal(const StructuredGrid& grid)
{
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  const std::int64_t total = grid.NumberOfNodes();
  for (std::int64_t p = 0; p < total; ++p)
  {
    const glm::dvec3 x = grid.Point(p);
    lo = glm::min(lo, x);
    hi = glm::max(hi, x);
  }
  return total > 0 ? glm::length(hi - lo) : 0.0;
}

bool DetectPeriodicAxis(const StructuredGrid& grid, int axis, double relativeTolerance)
{
  return DetectPeriodicAxis(grid, axis, relativeTolerance, BoundingBoxDiagonal(grid));
}

bool DetectPeriodicAxis(
  const StructuredGrid& grid, int axis, double relativeTolerance, double diagonal)
{
  const int n = grid.Dims[axis];
  if (n < 4)
  {
    return false;
  }
  const double tol = relativeTolerance * diagonal;
  if (!(tol > 0.0))
  {
    return false;
  }
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  double seam = 0.0, thickness = 0.0;
  for (int q = 0; q < grid.Dims[a2]; ++q)
  {
    for (int p = 0; p < grid.Dims[a1]; ++p)
    {
      int c0[3], c1[3], cl[3];
      c0[axis] = 0;
      c1[axis] = 1;
      cl[axis] = n - 1;
      c0[a1] = c1[a1] = cl[a1] = p;
      c0[a2] = c1[a2] = cl[a2] = q;
      const glm::dvec3 x0 = grid.Point(grid.NodeIndex(c0[0], c0[1], c0[2]));
      seam = std::max(seam, glm::length(grid.Point(grid.NodeIndex(cl[0], cl[1], cl[2])) - x0));
      thickness =
        std::max(thickness, glm::length(grid.Point(grid.NodeIndex(c1[0], c1[1], c1[2])) - x0));
    }
  }
  return seam <= tol && thickness > tol;
}

glm::dvec3 FlatGridNormal(const StructuredGrid& grid)
{
  int active[2], na = 0;
  for (int a = 0; a < 3 && na < 2; ++a)
  {
    if (grid.Dims[a] > 1)
    {
      active[na++] = a;
    }
  }
  if (na < 2)
  {
    return glm::dvec3(0, 0, 1);
  }
  glm::dvec3 sum(0.0);
  const int ea = active[0], eb = active[1];
  for (int q = 0; q + 1 < grid.Dims[eb]; ++q)
  {
    for (int p = 0; p + 1 < grid.Dims[ea]; ++p)
    {
      int c00[3] = { 0, 0, 0 };
      c00[ea] = p;
      c00[eb] = q;
      int c11[3] = { c00[0], c00[1], c00[2] }, c10[3] = { c00[0], c00[1], c00[2] },
          c01[3] = { c00[0], c00[1], c00[2] };
      c11[ea]++;
      c11[eb]++;
      c10[ea]++;
      c01[eb]++;
      const glm::dvec3 d1 = grid.Point(grid.NodeIndex(c11[0], c11[1], c11[2])) -
        grid.Point(grid.NodeIndex(c00[0], c00[1], c00[2]));
      const glm::dvec3 d2 = grid.Point(grid.NodeIndex(c01[0], c01[1], c01[2])) -
        grid.Point(grid.NodeIndex(c10[0], c10[1], c10[2]));
      sum += glm::cross(d1, d2);
    }
  }
  const double l = glm::length(sum);
  return (l > 0.0 && std::isfinite(l)) ? sum / l : glm::dvec3(0, 0, 1);
}

std::int64_t NumberOfCells(const StructuredGrid& grid)
{
  std::int64_t n = 1;
  for (int a = 0; a < 3; ++a)
  {
    n *= std::max(grid.Dims[a] - 1, 1);
  }
  return n;
}

void CellScaledJacobianRange(
  const StructuredGrid& grid, std::int64_t cell, double& minJ, double& maxJ)
{
  int cd[3];
  for (int a = 0; a < 3; ++a)
  {
    cd[a] = std::max(grid.Dims[a] - 1, 1);
  }
  const int c[3] = { int(cell % cd[0]), int((cell / cd[0]) % cd[1]),
    int(cell / (std::int64_t(cd[0]) * cd[1])) };
  // The cell's 8 corner positions (a flat axis repeats its only plane).
  glm::dvec3 x[8];
  for (int corner = 0; corner < 8; ++corner)
  {
    int n[3];
    for (int a = 0; a < 3; ++a)
    {
      n[a] = c[a] + (grid.Dims[a] > 1 ? (corner >> a) & 1 : 0);
    }
    x[corner] = grid.Point(grid.NodeIndex(n[0], n[1], n[2]));
  }
  // Its 12 edges, 4 per axis, oriented along +axis; edge[a][q] starts at the corner whose
  // other two offsets are the bits of q (in increasing axis order).
  glm::dvec3 edge[3][4];
  double len[3][4];
  for (int a = 0; a < 3; ++a)
  {
    const int b = (a + 1) % 3, d = (a + 2) % 3, lo = std::min(b, d), hi = std::max(b, d);
    for (int q = 0; q < 4; ++q)
    {
      const int start = ((q & 1) << lo) | (((q >> 1) & 1) << hi);
      edge[a][q] = grid.Dims[a] > 1 ? x[start | (1 << a)] - x[start] : glm::dvec3(0.0);
      len[a][q] = glm::length(edge[a][q]);
    }
  }
  minJ = std::numeric_limits<double>::max();
  maxJ = -std::numeric_limits<double>::max();
  const int nflat = grid.NumberOfFlatAxes();
  int act[2] = { 0, 1 }, na = 0;
  for (int a = 0; a < 3 && na < 2; ++a)
  {
    if (grid.Dims[a] > 1)
    {
      act[na++] = a;
    }
  }
  for (int corner = 0; corner < 8; ++corner)
  {
    bool skip = false;
    int q[3];
    for (int a = 0; a < 3; ++a)
    {
      skip = skip || (grid.Dims[a] == 1 && ((corner >> a) & 1));
      const int b = (a + 1) % 3, d = (a + 2) % 3, lo = std::min(b, d), hi = std::max(b, d);
      q[a] = ((corner >> lo) & 1) | (((corner >> hi) & 1) << 1);
    }
    if (skip)
    {
      continue;
    }
    double scaled = 1.0;
    if (nflat == 0)
    {
      const double l = len[0][q[0]] * len[1][q[1]] * len[2][q[2]];
      scaled =
        l > 0.0 ? glm::dot(edge[0][q[0]], glm::cross(edge[1][q[1]], edge[2][q[2]])) / l : 0.0;
    }
    else if (nflat == 1)
    {
      const glm::dvec3& ea = edge[act[0]][q[act[0]]];
      const glm::dvec3& eb = edge[act[1]][q[act[1]]];
      const double l = len[act[0]][q[act[0]]] * len[act[1]][q[act[1]]];
      // Sign convention: (e_a x e_b) . n for the active axes in cyclic order of the flat one.
      const bool cyclic = (act[0] + 1) % 3 == act[1];
      const glm::dvec3 cr = cyclic ? glm::cross(ea, eb) : glm::cross(eb, ea);
      scaled = l > 0.0 ? glm::dot(cr, grid.FlatNormal) / l : 0.0;
    }
    minJ = std::min(minJ, scaled);
    maxJ = std::max(maxJ, scaled);
  }
}

void UnitEdges(const StructuredGrid& grid, std::int64_t begin, std::int64_t end, EdgeReal* out)
{
  const int nx = grid.Dims[0], ny = grid.Dims[1];
  const std::int64_t stride[3] = { 1, nx, std::int64_t(nx) * ny };
  int ijk[3] = { int(begin % nx), int((begin / nx) % ny), int(begin / stride[2]) };
  for (std::int64_t n = begin; n < end; ++n)
  {
    NodeUnitEdges(grid, n, ijk, stride, out);
    if (++ijk[0] == nx)
    {
      ijk[0] = 0;
      if (++ijk[1] == ny)
      {
        ijk[1] = 0;
        ++ijk[2];
      }
    }
  }
}

CURVIFLOW_VECTOR_CLONES void SolidCellScaledJacobianRanges(const StructuredGrid& grid,
  const EdgeReal* unitEdges, double tolerance, std::int64_t begin, std::int64_t end, double* minJ,
  double* maxJ)
{
  // Where a decision is closer than this to its threshold, the cell is recomputed exactly.
  const double margin = ScaledJacobianRefineMargin;
  auto undecided = [tolerance, margin](double x)
  { return std::abs(std::abs(x) - tolerance) < margin || std::abs(x) < margin; };
  const int cx = grid.Dims[0] - 1, cy = grid.Dims[1] - 1;
  const std::int64_t sy = grid.Dims[0], sz = std::int64_t(grid.Dims[0]) * grid.Dims[1];
  const std::int64_t plane = grid.NumberOfNodes();
  std::vector<EdgeReal> rowLo(std::max(cx, 0)), rowHi(std::max(cx, 0));
  // Cells are taken a row (fixed j, k) at a time: for each corner, the three edges of
  // consecutive cells are consecutive values of each plane (a loop the compiler vectorises).
  for (std::int64_t cell = begin; cell < end;)
  {
    const std::int64_t row = cell / cx;
    const int ci = int(cell - row * cx);
    const std::int64_t count = std::min<std::int64_t>(cx - ci, end - cell);
    const std::int64_t n0 = ci + (row % cy) * sy + (row / cy) * sz;
    EdgeReal* lo = rowLo.data();
    EdgeReal* hi = rowHi.data();
    std::fill(lo, lo + count, std::numeric_limits<EdgeReal>::max());
    std::fill(hi, hi + count, -std::numeric_limits<EdgeReal>::max());
    for (int corner = 0; corner < 8; ++corner)
    {
      const int o0 = corner & 1, o1 = (corner >> 1) & 1, o2 = corner >> 2;
      // The corner's edge along each axis starts at the corner with that offset cleared.
      const EdgeReal* a = unitEdges + n0 + o1 * sy + o2 * sz;
      const EdgeReal* b = unitEdges + 3 * plane + n0 + o0 + o2 * sz;
      const EdgeReal* c = unitEdges + 6 * plane + n0 + o0 + o1 * sy;
      const EdgeReal *ax = a, *ay = a + plane, *az = a + 2 * plane;
      const EdgeReal *bx = b, *by = b + plane, *bz = b + 2 * plane;
      const EdgeReal *cxp = c, *cyp = c + plane, *czp = c + 2 * plane;
      for (std::int64_t t = 0; t < count; ++t)
      {
        const EdgeReal scaled = ax[t] * (by[t] * czp[t] - bz[t] * cyp[t]) +
          ay[t] * (bz[t] * cxp[t] - bx[t] * czp[t]) + az[t] * (bx[t] * cyp[t] - by[t] * cxp[t]);
        lo[t] = std::min(lo[t], scaled);
        hi[t] = std::max(hi[t], scaled);
      }
    }
    for (std::int64_t t = 0; t < count; ++t)
    {
      minJ[cell + t] = lo[t];
      maxJ[cell + t] = hi[t];
      if (undecided(lo[t]) || undecided(hi[t]) || std::abs(double(lo[t]) + hi[t]) < margin)
      {
        CellScaledJacobianRange(grid, cell + t, minJ[cell + t], maxJ[cell + t]);
      }
    }
    cell += count;
  }
}

void ClassifyCells(const double* minJ, const double* maxJ, int orientation, double tolerance,
  std::int64_t begin, std::int64_t end, std::uint8_t* cellFlags)
{
  for (std::int64_t c = begin; c < end; ++c)
  {
    const double lo = orientation >= 0 ? minJ[c] : -maxJ[c];
    if (lo < -tolerance)
    {
      cellFlags[c] |= CellFolded;
    }
    else if (lo <= tolerance)
    {
      cellFlags[c] |= CellDegenerate;
    }
  }
}

} // namespace curviflow
