# Evaluation: the paper's metrics (dynamic-cell density, point-wise SA/DA/AA)
# and what the paper could not measure (residual cells of departed objects
# per scan, false removal), plus runners that build a map of a sequence and
# measure it. Metrics read the map by const reference; nothing here prints.
if(NOT TARGET cndt_octomap_io OR NOT TARGET cndt_octomap_sim OR NOT TARGET cndt_octomap_registration)
  message(STATUS "eval module not built: it needs the io, sim and registration modules")
  return()
endif()
cndt_add_module(eval
  BenchmarkScore.cpp
  DynamicDensity.cpp
  DynamicMapExport.cpp
  Experiments.cpp
  Lifelong.cpp
  LifelongTotals.cpp
  MapVariant.cpp
  PointAccuracy.cpp
  PointClassification.cpp
  RadiusSearch.cpp
  Scoring.cpp
  Spread.cpp
)
# The lifelong metric reads the simulator's ground-truth records (public
# headers); the runners read logs through io and refine poses through
# registration (both private).
target_link_libraries(cndt_octomap_eval PUBLIC cndt_octomap cndt_octomap_sim PRIVATE
  cndt_octomap_io cndt_octomap_registration TBB::tbb)
