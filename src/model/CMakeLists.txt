target_sources(rheochaos PRIVATE
  flow_curve.cpp
  validation.cpp
  packing_law.cpp
  model_parameters.cpp
  boundary_condition.cpp)
