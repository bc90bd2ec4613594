wiresim_library(wiresim_beam
  SOURCES
    beam_element.cc
    gauss_legendre.cc
    section.cc
  DEPS
    Eigen3::Eigen
)
