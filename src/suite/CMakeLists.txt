# quatview_suite: `quatview test`, snapshot suites for CI: a suite read into batch jobs (suite.h), each
# case drawn by the render session and checked against its baseline (suite_run.h; a sequence frame by
# frame, suite_sequence_check.h) in worker processes
# (suite_workers.h) with a progress line (suite_progress.h); and what it hands people and CI from its
# results document (suite_results.h): the report page, JUnit XML and the shards' merge (suite_report.h),
# with their markup escaping (markup_text.h).
quatview_layer(suite
  SOURCES test_command.cpp suite.cpp suite_run.cpp case_check.cpp suite_sequence_check.cpp suite_workers.cpp suite_progress.cpp suite_results.cpp
          suite_junit.cpp suite_merge.cpp suite_report.cpp suite_report_page.cpp markup_text.cpp
  DEPENDS commands cli viewer verify render host gltf scene image core
  PRIVATE Threads::Threads)
