# wiresim_reports: metrics, limit checks and report documents from a job and its results.
add_library(wiresim_reports STATIC
  cable_clearance_summary.cc
  critical_points.cc
  compare.cc
  documents.cc
  html_parts.cc
  key_frames.cc
  limit_checks.cc
  metrics.cc
  plot.cc
  sliding_metrics.cc
  sliding_summary.cc
  sweep_documents.cc
  twist_plots.cc
  twist_summary.cc
)
target_include_directories(wiresim_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wiresim_reports PUBLIC wiresim_sim wiresim_sweep nlohmann_json::nlohmann_json fmt::fmt)
