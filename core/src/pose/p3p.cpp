#include "docksight/pose/p3p.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace docksight::core {

namespace {

// ours = M cv: xi = z, mu = x, nu = y (a cyclic permutation, det +1).
Eigen::Matrix3d cvToOurs() {
  Eigen::Matrix3d m;
  m << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return m;
}

}  // namespace

// The three-point pose, after Persson and Nordberg's "Lambda Twist" (ECCV 2018): with unit rays
// y_i and unknown depths l_i, the camera points l_i y_i must keep the triangle's side lengths:
//   l_i^2 + l_j^2 - 2 b_ij l_i l_j = a_ij,   b_ij = y_i . y_j,   a_ij = |x_i - x_j|^2.
// Each side is a quadratic form L^T M_ij L = a_ij in L = (l_1, l_2, l_3). Eliminating the
// right-hand sides gives two homogeneous conics, D1 = a23 M12 - a12 M23 and
// D2 = a23 M13 - a13 M23, whose (up to four) common points are the solutions' depth ratios.
// One degenerate member D0 of their pencil (det D0 = 0, a cubic) is a pair of lines through
// those points; each line meets D1 or D2 in two of them (a quadratic), the a_ij fix the scale,
// Newton's method on the three side equations polishes the depths, and the rotation follows
// from the two congruent triangles.
namespace p3p {
namespace {

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

// Tolerances relative to normalised quantities (every matrix below is scaled to norm ~1).
constexpr double kDegenerateSine = 1e-10;     // collinear body points, coincident rays
constexpr double kCubicDoubleRoot = 1e-12;    // |det| at a turning point taken for a double root
constexpr double kComplexTolerance = 1e-8;    // a discriminant this far below 0 counts as 0
constexpr double kSideResidual = 1e-7;        // side equations' relative residual worth a pose
constexpr double kRayResidual = 1e-9;         // a solution's largest ray misfit (rad)
constexpr double kDuplicateDepth = 1e-9;      // depths this close (relative) are one solution
constexpr double kPencilRange = 1.0625;       // |gamma| searched per form (the two overlap)
constexpr int kNewtonSteps = 8;
constexpr int kStepHalvings = 8;

Matrix3 sideForm(int i, int j, double b) {
  Matrix3 m = Matrix3::Zero();
  m(i, i) = 1.0;
  m(j, j) = 1.0;
  m(i, j) = -b;
  m(j, i) = -b;
  return m;
}

Matrix3 adjugate(const Matrix3& m) {
  Matrix3 a;
  a(0, 0) = m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1);
  a(0, 1) = m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2);
  a(0, 2) = m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1);
  a(1, 0) = m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2);
  a(1, 1) = m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0);
  a(1, 2) = m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2);
  a(2, 0) = m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0);
  a(2, 1) = m(0, 1) * m(2, 0) - m(0, 0) * m(2, 1);
  a(2, 2) = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  return a;
}

// The unit vector spanning the null space of a rank-2 matrix: the longest cross product of two
// of its rows (the best conditioned pair). Zero when every pair is (numerically) parallel.
Vector3 nullVector(const Matrix3& m) {
  const Vector3 r0 = m.row(0).transpose(), r1 = m.row(1).transpose(), r2 = m.row(2).transpose();
  const std::array<Vector3, 3> c{r0.cross(r1), r0.cross(r2), r1.cross(r2)};
  std::size_t best = 0;
  for (std::size_t k = 1; k < 3; ++k)
    if (c[k].squaredNorm() > c[best].squaredNorm()) best = k;
  const double n = c[best].norm();
  return n > 0.0 ? Vector3(c[best] / n) : Vector3::Zero();
}

// Real roots in [-range, range] of c3 x^3 + c2 x^2 + c1 x + c0 (any coefficient may vanish),
// into `roots`; returns how many. The interval is cut at the turning points, a sign change
// in a piece is refined by safeguarded Newton; a turning point where the value is nearly zero
// is a (near-)double root, which has no sign change to find.
std::size_t cubicRootsInRange(const std::array<double, 4>& c, double range, std::array<double, 5>& roots) {
  const double scale = std::abs(c[0]) + std::abs(c[1]) + std::abs(c[2]) + std::abs(c[3]);
  if (!(scale > 0.0)) return 0;
  const auto f = [&](double v) { return ((c[3] * v + c[2]) * v + c[1]) * v + c[0]; };
  const auto df = [&](double v) { return (3.0 * c[3] * v + 2.0 * c[2]) * v + c[1]; };
  std::array<double, 4> cuts{-range, range, range, range};
  std::size_t n_cuts = 1;
  std::array<double, 2> turning{};
  std::size_t n_turning = 0;
  // Turning points: 3 c3 v^2 + 2 c2 v + c1 = 0, in the cancellation-free form.
  const double qa = 3.0 * c[3], qb = 2.0 * c[2], qc = c[1];
  if (qa != 0.0) {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
      if (q != 0.0) turning[n_turning++] = q / qa;
      if (q != 0.0) turning[n_turning++] = qc / q;
      else turning[n_turning++] = 0.0;
    }
  } else if (qb != 0.0) {
    turning[n_turning++] = -qc / qb;
  }
  if (n_turning == 2 && turning[0] > turning[1]) std::swap(turning[0], turning[1]);
  for (std::size_t k = 0; k < n_turning; ++k)
    if (turning[k] > -range && turning[k] < range) cuts[n_cuts++] = turning[k];
  cuts[n_cuts++] = range;

  std::size_t count = 0;
  for (std::size_t k = 0; k + 1 < n_cuts; ++k) {
    double lo = cuts[k], hi = cuts[k + 1];
    double f_lo = f(lo);
    const double f_hi = f(hi);
    if (f_lo == 0.0) {
      roots[count++] = lo;
      continue;
    }
    if (f_lo * f_hi >= 0.0) continue;
    double v = 0.5 * (lo + hi);
    for (int iteration = 0; iteration < 100; ++iteration) {
      const double fv = f(v);
      if (fv == 0.0) break;
      if ((fv < 0.0) == (f_lo < 0.0)) {
        lo = v;
        f_lo = fv;
      } else {
        hi = v;
      }
      const double slope = df(v);
      double next = slope != 0.0 ? v - fv / slope : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - v) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(v))) {
        v = next;
        break;
      }
      v = next;
    }
    roots[count++] = v;
  }
  const double f_end = f(range);
  if (f_end == 0.0) roots[count++] = range;
  for (std::size_t k = 0; k < n_turning && count < roots.size(); ++k)
    if (std::abs(turning[k]) <= range && std::abs(f(turning[k])) <= kCubicDoubleRoot * scale)
      roots[count++] = turning[k];
  return count;
}

// A degenerate member of the pencil as its pair of lines: D0 = s+ e+ e+^T + s- e- e-^T
// (s+ > 0 > s-) vanishes exactly on the planes normal to sqrt(s+) e+ -/+ sqrt(-s-) e-, which
// both contain the null vector n. `balance` = -s+ s- / (s+^2 + s-^2) says how far the pair is
// from a double line (0) or from no real line at all (< 0).
struct LinePair final {
  std::array<Vector3, 2> normal{};
  std::size_t lines = 0;
  Vector3 null = Vector3::Zero();
  double balance = -std::numeric_limits<double>::infinity();
};

LinePair linePair(const Matrix3& d0_raw) {
  LinePair pair;
  const double norm = d0_raw.norm();
  if (!(norm > 0.0)) return pair;
  const Matrix3 d0 = d0_raw / norm;
  pair.null = nullVector(d0);
  if (pair.null.isZero()) return pair;
  // With one eigenvalue zero, the other two solve s^2 - trace s + (sum of principal minors) = 0.
  const double trace = d0.trace();
  const double minors = d0(0, 0) * d0(1, 1) - d0(0, 1) * d0(1, 0) + d0(0, 0) * d0(2, 2) - d0(0, 2) * d0(2, 0) +
                        d0(1, 1) * d0(2, 2) - d0(1, 2) * d0(2, 1);
  const double root = std::sqrt(std::max(trace * trace - 4.0 * minors, 0.0));
  const double s_big = trace >= 0.0 ? 0.5 * (trace + root) : 0.5 * (trace - root);
  if (s_big == 0.0) return pair;
  const double s_small = minors / s_big;
  pair.balance = -s_big * s_small / (s_big * s_big + s_small * s_small);
  if (pair.balance < -kComplexTolerance) return pair;
  // The eigenvector of the larger eigenvalue (simple: the others are 0 and s_small).
  const Vector3 e_big = nullVector(d0 - s_big * Matrix3::Identity());
  if (e_big.isZero()) return pair;
  const Vector3 e_small = pair.null.cross(e_big).normalized();
  const double w_big = std::sqrt(std::abs(s_big));
  const double w_small = pair.balance > 0.0 ? std::sqrt(std::abs(s_small)) : 0.0;
  pair.normal[0] = w_big * e_big + w_small * e_small;
  pair.normal[1] = w_big * e_big - w_small * e_small;
  pair.lines = w_small > 0.0 ? 2 : 1;
  return pair;
}

struct Sides final {
  std::array<Vector3, 3> y{};  // unit rays
  std::array<double, 3> b{};   // b12, b13, b23
  std::array<double, 3> a{};   // a12, a13, a23 (normalised by the largest)
};

constexpr std::array<std::array<int, 2>, 3> kPairs{{{0, 1}, {0, 2}, {1, 2}}};

// The side equations' residuals |l_i y_i - l_j y_j|^2 - a_ij and their Jacobian, from the
// difference vectors: with nearly parallel rays (a small triangle far away) the expanded
// form l_i^2 + l_j^2 - 2 b_ij l_i l_j cancels and loses the digits that fix the depths.
Vector3 sideResiduals(const Sides& s, const Vector3& l, Matrix3* jacobian = nullptr) {
  Vector3 r;
  if (jacobian != nullptr) jacobian->setZero();
  for (std::size_t k = 0; k < 3; ++k) {
    const int i = kPairs[k][0], j = kPairs[k][1];
    const Vector3 d = l(i) * s.y[static_cast<std::size_t>(i)] - l(j) * s.y[static_cast<std::size_t>(j)];
    const auto row = static_cast<Eigen::Index>(k);
    r(row) = d.squaredNorm() - s.a[k];
    if (jacobian != nullptr) {
      (*jacobian)(row, i) = 2.0 * d.dot(s.y[static_cast<std::size_t>(i)]);
      (*jacobian)(row, j) = -2.0 * d.dot(s.y[static_cast<std::size_t>(j)]);
    }
  }
  return r;
}

// Newton's method on the three side equations, each step shortened until it lowers the
// residual.
Vector3 polishDepths(const Sides& s, Vector3 l) {
  Matrix3 j;
  Vector3 r = sideResiduals(s, l, &j);
  double r_norm = r.squaredNorm();
  // The sides are normalised to at most 1: residuals at a few ulps are rounding, and further
  // steps would only halve their way to no improvement.
  constexpr double kRoundingResidual2 = 64.0 * std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
  for (int step = 0; step < kNewtonSteps && r_norm > kRoundingResidual2; ++step) {
    // Cramer's rule through the adjugate: a 3x3 solve without a factorisation.
    const double det = j.determinant();
    if (!(std::abs(det) > 0.0)) break;
    const Vector3 delta = adjugate(j) * (-r) / det;
    if (!delta.allFinite()) break;
    // Halve the step until it lowers the residual: near a double root, or with a thin
    // triangle, the Jacobian is nearly singular and the full step overshoots.
    Vector3 next = l + delta;
    Matrix3 j_next;
    Vector3 r_next = sideResiduals(s, next, &j_next);
    double next_norm = r_next.squaredNorm();
    for (int halving = 0; halving < kStepHalvings && !(next_norm < r_norm); ++halving) {
      next = 0.5 * (l + next);
      r_next = sideResiduals(s, next, &j_next);
      next_norm = r_next.squaredNorm();
    }
    if (!(next_norm < r_norm)) break;
    l = next;
    r = r_next;
    j = j_next;
    r_norm = next_norm;
  }
  return l;
}

// The rotation taking the body triangle onto the camera triangle: the product of the two
// orthonormal frames each triangle spans (an edge, the normal, their cross product).
Matrix3 triangleFrame(const std::array<Vector3, 3>& p) {
  const Vector3 e1 = (p[1] - p[0]).normalized();
  const Vector3 e3 = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
  Matrix3 f;
  f.col(0) = e1;
  f.col(1) = e3.cross(e1);
  f.col(2) = e3;
  return f;
}

std::size_t solve(const std::array<Eigen::Vector2d, 3>& pq, const std::array<Vector3, 3>& x,
                  std::array<RigidTransform, 4>& out) {
  for (std::size_t i = 0; i < 3; ++i)
    if (!pq[i].allFinite() || !x[i].allFinite()) return 0;
  // Collinear body points give a one-parameter family, not a finite set.
  const Vector3 e01 = x[1] - x[0], e02 = x[2] - x[0], e12 = x[2] - x[1];
  const double longest2 = std::max({e01.squaredNorm(), e02.squaredNorm(), e12.squaredNorm()});
  if (!(longest2 > 0.0) || e01.cross(e02).norm() <= kDegenerateSine * longest2) return 0;
  std::array<Vector3, 3> y;
  for (std::size_t i = 0; i < 3; ++i) y[i] = Vector3(1.0, pq[i].x(), pq[i].y()).normalized();
  for (const auto& [i, j] : kPairs)
    if (y[static_cast<std::size_t>(i)].cross(y[static_cast<std::size_t>(j)]).norm() <= kDegenerateSine) return 0;

  Sides s;
  s.y = y;
  s.b = {y[0].dot(y[1]), y[0].dot(y[2]), y[1].dot(y[2])};
  s.a = {e01.squaredNorm() / longest2, e02.squaredNorm() / longest2, e12.squaredNorm() / longest2};
  const Matrix3 m12 = sideForm(0, 1, s.b[0]), m13 = sideForm(0, 2, s.b[1]), m23 = sideForm(1, 2, s.b[2]);
  const Matrix3 d1 = s.a[2] * m12 - s.a[0] * m23;
  const Matrix3 d2 = s.a[2] * m13 - s.a[1] * m23;

  // det(D1 + g D2) = det D1 + g tr(adj(D1) D2) + g^2 tr(adj(D2) D1) + g^3 det D2. The pencil is
  // searched as D1 + g D2 and as g D1 + D2 with |g| <= ~1, so no member needs a huge g.
  const double c0 = d1.determinant(), c3 = d2.determinant();
  const double c1 = (adjugate(d1) * d2).trace(), c2 = (adjugate(d2) * d1).trace();
  LinePair best;
  Matrix3 meet;  // the pencil member intersected with the chosen lines
  for (int form = 0; form < 2; ++form) {
    const std::array<double, 4> coefficients = form == 0 ? std::array<double, 4>{c0, c1, c2, c3}
                                                         : std::array<double, 4>{c3, c2, c1, c0};
    std::array<double, 5> roots{};
    const std::size_t n_roots = cubicRootsInRange(coefficients, kPencilRange, roots);
    for (std::size_t r = 0; r < n_roots; ++r) {
      const Matrix3 d0 = form == 0 ? Matrix3(d1 + roots[r] * d2) : Matrix3(roots[r] * d1 + d2);
      const LinePair pair = linePair(d0);
      // On the lines of D0 = D1 + g D2, D1 = -g D2 with |g| <= ~1: D2 is the better scaled
      // member to meet (and D1 in the other form).
      if (pair.lines > 0 && pair.balance > best.balance) {
        best = pair;
        meet = form == 0 ? d2 : d1;
      }
    }
  }
  if (best.lines == 0) return 0;

  const double meet_norm = meet.norm();
  std::size_t count = 0;
  std::array<Vector3, 4> found_depths{};
  for (std::size_t line = 0; line < best.lines; ++line) {
    // Orthonormal basis of the plane of depth vectors on this line: the lines' common point
    // and the in-plane direction normal to it.
    const Vector3 u1 = best.null;
    const Vector3 u2 = best.normal[line].cross(u1).normalized();
    if (!u2.allFinite()) continue;
    const double s00 = u1.dot(meet * u1), s01 = u1.dot(meet * u2), s11 = u2.dot(meet * u2);
    const double s_norm2 = s00 * s00 + 2.0 * s01 * s01 + s11 * s11;
    if (!(s_norm2 > kComplexTolerance * kComplexTolerance * meet_norm * meet_norm)) continue;  // a common line
    double disc = s01 * s01 - s00 * s11;
    if (disc < -kComplexTolerance * s_norm2) continue;  // the line meets the conic in complex points
    disc = std::max(disc, 0.0);
    // s00 a^2 + 2 s01 a b + s11 b^2 = 0, solved for the ratio of the smaller coefficient's
    // variable, in the form without cancellation.
    const bool swap = std::abs(s11) > std::abs(s00);
    const double qa = swap ? s11 : s00, qc = swap ? s00 : s11;
    // The roots as directions (ratio numerator, denominator): q / qa and qc / q.
    const double q = -(s01 + std::copysign(std::sqrt(disc), s01));
    const std::array<std::array<double, 2>, 2> roots{{{q, qa}, {qc, q}}};
    const std::size_t n_roots = disc > 0.0 ? 2 : 1;
    for (std::size_t k = 0; k < n_roots; ++k) {
      const double alpha = swap ? roots[k][1] : roots[k][0], beta = swap ? roots[k][0] : roots[k][1];
      Vector3 l = alpha * u1 + beta * u2;
      if (!(l.squaredNorm() > 0.0)) continue;
      if (l.sum() < 0.0) l = -l;
      // The scale from the three sides at once.
      double form_sum = 0.0;
      for (std::size_t side = 0; side < 3; ++side) {
        const double li = l(kPairs[side][0]), lj = l(kPairs[side][1]);
        form_sum += li * li + lj * lj - 2.0 * s.b[side] * li * lj;
      }
      if (!(form_sum > 0.0)) continue;
      l *= std::sqrt((s.a[0] + s.a[1] + s.a[2]) / form_sum);
      l = polishDepths(s, l);
      if (!l.allFinite() || l.minCoeff() <= 0.0) continue;
      if (sideResiduals(s, l).cwiseAbs().maxCoeff() > kSideResidual) continue;
      bool duplicate = false;
      for (std::size_t f = 0; f < count; ++f)
        duplicate = duplicate || (found_depths[f] - l).norm() <= kDuplicateDepth * l.norm();
      if (duplicate || count == out.size()) continue;

      const double scale = std::sqrt(longest2);
      const std::array<Vector3, 3> camera{scale * l(0) * y[0], scale * l(1) * y[1], scale * l(2) * y[2]};
      const Matrix3 rotation = triangleFrame(camera) * triangleFrame(x).transpose();
      const Vector3 position = (camera[0] + camera[1] + camera[2]) / 3.0 - rotation * ((x[0] + x[1] + x[2]) / 3.0);
      // A (near-)double root polished as far as it goes, or a near-real complex pair, may fit
      // the sides only approximately: a solution must put every point on its ray.
      bool on_rays = rotation.allFinite() && position.allFinite();
      for (std::size_t i = 0; i < 3 && on_rays; ++i) {
        const Vector3 p = rotation * x[i] + position;
        on_rays = p.x() > 0.0 && (p.normalized() - y[i]).norm() <= kRayResidual;
      }
      if (!on_rays) continue;
      found_depths[count] = l;
      out[count++] = RigidTransform{rotation, position};
    }
  }
  return count;
}

}  // namespace
}  // namespace p3p

Pose poseFromOpenCv(const Eigen::Matrix3d& rotation_cv, const Eigen::Vector3d& translation_cv) {
  const Eigen::Matrix3d m = cvToOurs();
  return Pose::fromRotation(m * rotation_cv, m * translation_cv);
}

void poseToOpenCv(const Pose& pose, Eigen::Matrix3d& rotation_cv, Eigen::Vector3d& translation_cv) {
  const Eigen::Matrix3d mt = cvToOurs().transpose();
  rotation_cv = mt * pose.rotation();
  translation_cv = mt * pose.position_m;
}

std::size_t enumerateP3P(const std::array<Eigen::Vector2d, 3>& pq, const std::array<Eigen::Vector3d, 3>& x,
                         std::array<RigidTransform, 4>& out) {
  return p3p::solve(pq, x, out);
}

std::size_t enumerateP3P(const std::array<Eigen::Vector2d, 3>& pq, const std::array<Eigen::Vector3d, 3>& x,
                         std::array<Pose, 4>& out) {
  std::array<RigidTransform, 4> rigid;
  const std::size_t solutions = p3p::solve(pq, x, rigid);
  std::size_t count = 0;
  for (std::size_t k = 0; k < solutions; ++k) {
    // The Euler form must reproduce the points in front of the camera (it does, except where
    // it is not finite).
    const Pose pose = Pose::fromRotation(rigid[k].rotation, rigid[k].position_m);
    bool in_front = pose.isFinite();
    for (std::size_t i = 0; i < 3 && in_front; ++i) in_front = pose.toCamera(x[i]).x() > 0.0;
    if (in_front) out[count++] = pose;
  }
  return count;
}

std::vector<Pose> enumerateP3P(const std::array<Eigen::Vector2d, 3>& pq, const std::array<Eigen::Vector3d, 3>& x) {
  std::array<Pose, 4> solutions;
  const std::size_t count = enumerateP3P(pq, x, solutions);
  return std::vector<Pose>(solutions.begin(), solutions.begin() + static_cast<std::ptrdiff_t>(count));
}

double poseDistance(const Pose& a, const Pose& reference) {
  const Eigen::Matrix3d relative = a.rotation().transpose() * reference.rotation();
  const double cos_angle = std::clamp((relative.trace() - 1.0) / 2.0, -1.0, 1.0);
  const double range = std::max(reference.range_m(), 1e-9);
  return std::acos(cos_angle) + (a.position_m - reference.position_m).norm() / range;
}

CandidateChoice chooseCandidate(const std::vector<Pose>& candidates, const std::optional<Pose>& prior,
                                double ambiguity_ratio) {
  CandidateChoice choice;
  if (candidates.size() < 2) return choice;
  std::vector<double> score(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i)
    score[i] = prior ? poseDistance(candidates[i], *prior)
                     : std::abs(candidates[i].roll_rad) + std::abs(candidates[i].pitch_rad);
  std::size_t best = 0;
  for (std::size_t i = 1; i < score.size(); ++i)
    if (score[i] < score[best]) best = i;
  double runner_up = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < score.size(); ++i)
    if (i != best) runner_up = std::min(runner_up, score[i]);
  choice.index = best;
  if (!prior) {
    choice.ambiguous = true;
    choice.note = "ambiguous P3P: " + std::to_string(candidates.size()) +
                  " solutions fit exactly and there is no prior; the most level one was taken";
  } else if (runner_up < ambiguity_ratio * score[best]) {
    choice.ambiguous = true;
    choice.note = "ambiguous P3P: two solutions are about equally close to the prior";
  }
  return choice;
}

std::vector<Pose> distinctPoses(const std::vector<Pose>& candidates, double tolerance) {
  std::vector<Pose> kept;
  for (const Pose& c : candidates) {
    bool duplicate = false;
    for (const Pose& k : kept) duplicate = duplicate || poseDistance(c, k) < tolerance;
    if (!duplicate) kept.push_back(c);
  }
  return kept;
}

}  // namespace docksight::core
