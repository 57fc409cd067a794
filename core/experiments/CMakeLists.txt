# Experiments: sweep plans, the sweep runner, the adaptive design, sessions, modulated and step runs.
set(FINLAB_PLANS_DIR ${PROJECT_SOURCE_DIR}/resources/plans)
file(READ ${FINLAB_PLANS_DIR}/paper.json FINLAB_PLAN_PAPER)
file(READ ${FINLAB_PLANS_DIR}/adaptive.json FINLAB_PLAN_ADAPTIVE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${FINLAB_PLANS_DIR}/paper.json ${FINLAB_PLANS_DIR}/adaptive.json)
configure_file(builtin_plans.h.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_plans.h @ONLY)

target_sources(finlab_core PRIVATE
  sweep_plan.cpp sweep_result.cpp test_design.cpp adaptive_design.cpp sweep_runner.cpp
  sweep_session.cpp profile_runner.cpp
  sample_recorder.cpp session_metadata.cpp sweep_job.cpp profile_job.cpp)
