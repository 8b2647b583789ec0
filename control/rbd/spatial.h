#pragma once
// Spatial algebra for the rigid-body algorithms (Featherstone, "Rigid Body Dynamics
// Algorithms", ch. 2), written with 3-vectors and 3x3 blocks rather than 6x6 matrices: a 6x6
// product costs 216 multiplies, the block form of the same transform about 50.
//
// Ordering is linear first, everywhere in control/rbd: a motion (twist) is [v; w], a force
// (wrench) is [f; n]. A motion "of B expressed in B" is the velocity of the point of B at B's
// origin and B's angular velocity, both in B's axes (a body twist).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "control/math/vector6.h"

namespace moth::control::rbd {

using Vector3 = Eigen::Vector3d;
using control::Vector6;  // one definition, control/math/vector6.h
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
// Writable views accepted by the functions that fill caller storage: a whole matrix, or a block
// of 6 (3) rows of a larger column-major matrix (e.g. rows of a QP constraint matrix).
using Matrix6XRef = Eigen::Ref<Matrix6X, 0, Eigen::OuterStride<>>;
using Matrix3XRef = Eigen::Ref<Matrix3X, 0, Eigen::OuterStride<>>;
// Read-only vector arguments (q, v, a, tau): a VectorXd or a contiguous segment, no copy.
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;

inline Matrix3 skew(const Vector3& w) {
  Matrix3 S;
  S << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return S;
}

// Rotation by angle_rad about the unit axis (Rodrigues).
inline Matrix3 axis_rotation(const Vector3& axis, double angle_rad) {
  const double s = std::sin(angle_rad);
  const double c = std::cos(angle_rad);
  const double t = 1.0 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Matrix3 R;
  R << t * x * x + c, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return R;
}

// Placement of frame B in frame A (X_AB): R = R_AB, p = p_AB (B's origin in A).
struct Transform {
  Matrix3 R{Matrix3::Identity()};
  Vector3 p{Vector3::Zero()};
};

// X_AC = X_AB * X_BC.
inline void compose(const Transform& X_AB, const Transform& X_BC, Transform& X_AC) {
  X_AC.R.noalias() = X_AB.R * X_BC.R;
  X_AC.p.noalias() = X_AB.R * X_BC.p;
  X_AC.p += X_AB.p;
}

inline Transform compose(const Transform& X_AB, const Transform& X_BC) {
  Transform X_AC;
  compose(X_AB, X_BC, X_AC);
  return X_AC;
}

inline Transform inverse(const Transform& X_AB) {
  Transform X_BA;
  X_BA.R = X_AB.R.transpose();
  X_BA.p.noalias() = -(X_BA.R * X_AB.p);
  return X_BA;
}

// A motion of B expressed in B, re-expressed in A (about A's origin, in A's axes).
inline Vector6 motion_to_parent(const Transform& X_AB, const Vector6& m_B) {
  Vector6 m_A;
  m_A.tail<3>().noalias() = X_AB.R * m_B.tail<3>();
  m_A.head<3>().noalias() = X_AB.R * m_B.head<3>();
  m_A.head<3>() += X_AB.p.cross(m_A.tail<3>());
  return m_A;
}

// A motion expressed in A, re-expressed in B.
inline Vector6 motion_to_child(const Transform& X_AB, const Vector6& m_A) {
  Vector6 m_B;
  m_B.tail<3>().noalias() = X_AB.R.transpose() * m_A.tail<3>();
  const Vector3 v = m_A.head<3>() - X_AB.p.cross(m_A.tail<3>());
  m_B.head<3>().noalias() = X_AB.R.transpose() * v;
  return m_B;
}

// A force expressed in B (at B's origin), re-expressed in A (at A's origin).
inline Vector6 force_to_parent(const Transform& X_AB, const Vector6& f_B) {
  Vector6 f_A;
  f_A.head<3>().noalias() = X_AB.R * f_B.head<3>();
  f_A.tail<3>().noalias() = X_AB.R * f_B.tail<3>();
  f_A.tail<3>() += X_AB.p.cross(f_A.head<3>());
  return f_A;
}

// Spatial cross product on motions, v x m (RBDA eq. 2.31, linear first).
inline Vector6 cross_motion(const Vector6& v, const Vector6& m) {
  Vector6 out;
  out.head<3>() = v.tail<3>().cross(m.head<3>()) + v.head<3>().cross(m.tail<3>());
  out.tail<3>() = v.tail<3>().cross(m.tail<3>());
  return out;
}

// Spatial cross product of a motion on a force, v x* f (RBDA eq. 2.32, linear first).
inline Vector6 cross_force(const Vector6& v, const Vector6& f) {
  Vector6 out;
  out.head<3>() = v.tail<3>().cross(f.head<3>());
  out.tail<3>() = v.tail<3>().cross(f.tail<3>()) + v.head<3>().cross(f.head<3>());
  return out;
}

// Rigid-body (or composite) spatial inertia expressed in a frame O: mass, first moment
// h = m * c (c the centre of mass in O), rotational inertia about O's origin in O's axes.
// As a 6x6 matrix (linear first): [[m 1, -[h]x], [[h]x, I_O]].
struct Inertia {
  double mass{0.0};
  Vector3 h{Vector3::Zero()};
  Matrix3 I_O{Matrix3::Zero()};

  // A body of the given mass, centre of mass c_O and rotational inertia I_C about it.
  static Inertia from_com(double mass, const Vector3& c_O, const Matrix3& I_C) {
    Inertia I;
    I.mass = mass;
    I.h = mass * c_O;
    I.I_O = I_C - mass * skew(c_O) * skew(c_O);
    return I;
  }

  [[nodiscard]] Vector3 com() const { return h / mass; }
  [[nodiscard]] Matrix3 inertia_about_com() const {
    const Vector3 c = com();
    return I_O + mass * skew(c) * skew(c);
  }

  // Momentum of the body moving with twist m (both in O): [m v - h x w; I_O w + h x v].
  [[nodiscard]] Vector6 operator*(const Vector6& m) const {
    Vector6 f;
    f.head<3>() = mass * m.head<3>() - h.cross(m.tail<3>());
    f.tail<3>().noalias() = I_O * m.tail<3>();
    f.tail<3>() += h.cross(m.head<3>());
    return f;
  }

  [[nodiscard]] Matrix6 matrix() const {
    Matrix6 M;
    const Matrix3 H = skew(h);
    M.topLeftCorner<3, 3>() = mass * Matrix3::Identity();
    M.topRightCorner<3, 3>() = -H;
    M.bottomLeftCorner<3, 3>() = H;
    M.bottomRightCorner<3, 3>() = I_O;
    return M;
  }

  Inertia& operator+=(const Inertia& other) {
    mass += other.mass;
    h += other.h;
    I_O += other.I_O;
    return *this;
  }
};

// The inertia I_B (expressed in B) expressed in A, given X_AB. By the parallel-axis theorem,
// I_A = R I_B R^T - ([h_r]x [p]x + [p]x [h_r]x) - m [p]x^2 with h_r = R h_B; with
// [a]x [b]x = b a^T - (a.b) 1 this is R I_B R^T - (p k^T + k p^T) + 2 (k.p) 1, k = h_r + m p / 2,
// which needs no division by the mass and no 3x3 products beyond the rotation.
inline Inertia inertia_to_parent(const Transform& X_AB, const Inertia& I_B) {
  Inertia I_A;
  I_A.mass = I_B.mass;
  const Vector3 h_r = X_AB.R * I_B.h;
  const Vector3& p = X_AB.p;
  I_A.h = h_r + I_B.mass * p;
  const Vector3 k = h_r + (0.5 * I_B.mass) * p;
  Matrix3 RI;
  RI.noalias() = X_AB.R * I_B.I_O;
  I_A.I_O.noalias() = RI * X_AB.R.transpose();
  I_A.I_O.noalias() -= p * k.transpose();
  I_A.I_O.noalias() -= k * p.transpose();
  I_A.I_O.diagonal().array() += 2.0 * k.dot(p);
  return I_A;
}

}  // namespace moth::control::rbd
