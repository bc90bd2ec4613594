find_package(PNG REQUIRED)
wiresim_test(test_reports
  SOURCES
    compare_test.cc
    critical_points_test.cc
    default_job_test.cc
    documents_test.cc
    key_frames_test.cc
    metrics_test.cc
    limit_checks_test.cc
    twist_compare_test.cc
    twist_limits_test.cc
    report_html_test.cc
    sliding_report_test.cc
    sweep_documents_test.cc
  DEPS
    wiresim_reports
    wiresim_job
    PNG::PNG
)
add_dependencies(test_reports wiresim)
target_compile_definitions(test_reports PRIVATE WIRESIM_EXE="$<TARGET_FILE:wiresim>")
