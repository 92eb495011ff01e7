# Unit tests of tailsim_estimation (tailsim_add_test / tailsim_add_nasa_test).
tailsim_add_test(NAME estimation_test
  SOURCES coloured_residuals_test.cpp least_squares_test.cpp stepwise_regression_test.cpp
          regressor_pool_test.cpp aoa_bins_test.cpp breakpoint_fit_test.cpp
  LIBS tailsim_estimation)
tailsim_add_nasa_test(NAME estimation_nasa_test
  SOURCES sidpac_twin_otter_test.cpp
  LIBS tailsim_estimation)
tailsim_add_test(NAME estimation_conditioning_test
  SOURCES smoothing_test.cpp end_point_smoothing_test.cpp force_moment_coefficients_test.cpp
          data_compatibility_test.cpp
  LIBS tailsim_estimation)
tailsim_add_nasa_test(NAME estimation_conditioning_nasa_test
  SOURCES conditioning_nasa_test.cpp
  LIBS tailsim_estimation)
tailsim_add_nasa_test(NAME estimation_output_error_nasa_test
  SOURCES output_error_nasa_test.cpp
  LIBS tailsim_estimation)
tailsim_add_test(NAME estimation_output_error_test
  SOURCES output_error_test.cpp
  LIBS tailsim_estimation)
tailsim_add_nasa_test(NAME estimation_frequency_domain_nasa_test
  SOURCES frequency_domain_nasa_test.cpp
  LIBS tailsim_estimation)
tailsim_add_test(NAME estimation_frequency_domain_test
  SOURCES fourier_transform_test.cpp frequency_domain_test.cpp
  LIBS tailsim_estimation)
