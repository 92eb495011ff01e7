#pragma once
/// The composite state vector: every integrated state of a simulation in one fixed-size
/// Eigen vector, so one RK4 step advances all blocks together (rk4.h). Each model block
/// (rigid body, elevator circuit, pilot model, ...) owns a contiguous slot of its own
/// state size; a layout appends slots one after the other:
///   using Body = StateSlot<0, rigid_body::kSize>;
///   using Elevator = NextSlot<Body, elevator_circuit::kSize>;
///   using State = StateVector<T, Elevator::kEnd>;
///   RigidBodyState<T> xb = Body::get(x);  Body::view(dx) = rigid_body_derivative(...);
/// Slot bounds are checked at compile time; nothing is allocated on the heap.

#include <Eigen/Core>

namespace tailsim::simulator {

template <class T, int N>
using StateVector = Eigen::Matrix<T, N, 1>;

/// States [Begin, Begin + Size) of a composite state vector.
template <int Begin, int Size>
struct StateSlot {
  static_assert(Begin >= 0 && Size > 0, "a slot has a non-negative start and positive size");
  static constexpr int kBegin = Begin;
  static constexpr int kSize = Size;
  static constexpr int kEnd = Begin + Size;

  /// A copy of this slot's states as a Size-vector.
  template <class Derived>
  static Eigen::Matrix<typename Derived::Scalar, Size, 1> get(const Eigen::MatrixBase<Derived>& x) {
    static_assert(Derived::RowsAtCompileTime >= kEnd, "slot lies past the state vector");
    return x.template segment<Size>(Begin);
  }

  /// A writable view of this slot's states in x.
  template <class Derived>
  static auto view(Eigen::MatrixBase<Derived>& x) {
    static_assert(Derived::RowsAtCompileTime >= kEnd, "slot lies past the state vector");
    return x.template segment<Size>(Begin);
  }
};

/// The slot of Size states appended after Previous.
template <class Previous, int Size>
using NextSlot = StateSlot<Previous::kEnd, Size>;

}  // namespace tailsim::simulator
