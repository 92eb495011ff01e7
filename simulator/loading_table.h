#pragma once
/// An aircraft's loadings: mass and inertias at one or more listed weights, and the mass
/// properties at any weight between them. The inertias are linear in the weight between the
/// two listed loadings about it and held at the nearer one outside the list (a documented
/// choice: an aircraft file lists the loadings it has, e.g. the seed's Table 3.1 two
/// Twin Otter weights, and no loading model beyond them). The interpolation variable is the
/// weight in lbf as the aircraft file lists it (docs/aircraft.md), so a listed loading is
/// reproduced exactly; everything returned is SI (kg, kg m^2).

#include <string>
#include <vector>

#include "simulator/rigid_body.h"

namespace tailsim::simulator {

struct Loading {
  double weight_lb = 0.0;                             ///< lbf, the table's interpolation variable
  double ixx = 0.0, iyy = 0.0, izz = 0.0, ixz = 0.0;  ///< kg m^2 about the c.g., body axes
  friend bool operator==(const Loading&, const Loading&) = default;
};

struct LoadingTable {
  std::vector<Loading> loadings;  ///< ascending weight, at least one
  friend bool operator==(const LoadingTable&, const LoadingTable&) = default;

  /// True when there is at least one loading, the weights are finite, positive and strictly
  /// ascending and every loading's inertias are valid MassProperties; otherwise false with
  /// the broken rule in *why when why is not null.
  bool is_valid(std::string* why = nullptr) const;

  /// Mass properties at `weight_lb` (lbf): mass weight_lb x 0.45359237 kg, inertias as the
  /// header says. Throws std::invalid_argument for a non-positive or non-finite weight or
  /// an invalid table.
  MassProperties<double> at(double weight_lb) const;
};

}  // namespace tailsim::simulator
