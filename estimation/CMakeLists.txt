# tailsim_estimation: equation-error (stepwise regression) and output-error estimation.
# Uses flight_data and core.
add_library(tailsim_estimation STATIC
  coloured_residuals.cpp
  least_squares.cpp
  stepwise_regression.cpp
  regressor_pool.cpp
  aoa_bins.cpp
  breakpoint_fit.cpp
  smoothing.cpp
  end_point_smoothing.cpp
  force_moment_coefficients.cpp
  data_compatibility.cpp
  output_error.cpp
  fourier_transform.cpp
  frequency_domain_model.cpp
  frequency_domain_estimation.cpp
  output_error_model.cpp
  oe_lateral_model.cpp
  oe_longitudinal_model.cpp
)
tailsim_module(tailsim_estimation estimation)
target_link_libraries(tailsim_estimation
  PUBLIC tailsim_flight_data Eigen3::Eigen
  PRIVATE fmt::fmt Ceres::ceres)
