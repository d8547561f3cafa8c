target_sources(rheochaos PRIVATE
  csv_writer.cpp
  numeric_table.cpp)
