# tailsim_report: figures (gnuplot SVG) and self-contained HTML reports. Uses core.
add_library(tailsim_report STATIC
  figure.cpp
  html_report.cpp
)
tailsim_module(tailsim_report report)
target_link_libraries(tailsim_report PUBLIC tailsim_core PRIVATE fmt::fmt)
