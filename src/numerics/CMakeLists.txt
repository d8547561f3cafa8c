target_sources(rheochaos PRIVATE
  gsl_roots.cpp
  finite_difference_laplacian.cpp)
