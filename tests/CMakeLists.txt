find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per room; each *_test.cc under tests/<room>/ joins its room's binary.
file(GLOB OBSPACE_TEST_ROOMS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(room ${OBSPACE_TEST_ROOMS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${room})
    file(GLOB room_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*_test.cc)
    if(room_sources)
      # Every test binary has the LibTorch backend (the equivalence tests compare the two).
      add_executable(${room}_tests ${room_sources} ${CMAKE_CURRENT_SOURCE_DIR}/common/register_torch_backend.cc)
      target_compile_options(${room}_tests PRIVATE ${OBSPACE_WARNINGS})
      target_include_directories(${room}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(${room}_tests PRIVATE obspace_torch GTest::gtest GTest::gtest_main)
      gtest_discover_tests(${room}_tests DISCOVERY_TIMEOUT 60
                           PROPERTIES ENVIRONMENT "OBSPACE_BIN=$<TARGET_FILE:obspace>")
    endif()
  endif()
endforeach()

# The rooms' layering is enforced by the build: a file of the obs room sees
# obs, sim and util (built with everything), and an include of rl/ from it
# does not compile (built only by the test, which expects that error).
add_library(rooms_allowed OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/rooms/allowed.cc)
target_link_libraries(rooms_allowed PRIVATE obspace_obs)
add_library(rooms_upward OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/rooms/upward.cc)
target_link_libraries(rooms_upward PRIVATE obspace_obs)
add_test(NAME rooms_enforced COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target rooms_upward)
set_tests_properties(rooms_enforced PROPERTIES PASS_REGULAR_EXPRESSION "obspace/rl/learner.h: No such file or directory")

# CLI checks: exit codes and one-line errors of the obspace binary.
add_test(NAME cli_checks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:obspace>
         ${PROJECT_SOURCE_DIR})

# Task files end to end: a file-only robot listed, checked, trained, searched.
add_test(NAME task_file_cli_checks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/task_file_cli_test.sh $<TARGET_FILE:obspace>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(task_file_cli_checks PROPERTIES TIMEOUT 600)

# Deploying policies end to end: every shipped task, --verify's parity, a search folder, errors.
add_test(NAME deploy_cli_checks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deploy_cli_test.sh $<TARGET_FILE:obspace>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(deploy_cli_checks PROPERTIES TIMEOUT 300)

# Videos end to end: play --video on every shipped task, headless; same returns; errors.
add_test(NAME render_cli_checks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.sh $<TARGET_FILE:obspace>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(render_cli_checks PROPERTIES TIMEOUT 300)

# One-run search methods end to end: records, rerun, report, errors.
add_test(NAME one_run_cli_checks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/one_run_cli_test.sh $<TARGET_FILE:obspace>)
set_tests_properties(one_run_cli_checks PROPERTIES TIMEOUT 300)

# Experiments end to end: kill -9 and resume, MPI with 3 ranks, report, export.
add_test(NAME study_cli_checks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_cli_test.sh $<TARGET_FILE:obspace>)
set_tests_properties(study_cli_checks PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)

# Committed results: each results folder's report regenerates from its
# committed store, searches and probes, byte for byte.
add_test(NAME results_reports COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results_reports_test.sh $<TARGET_FILE:obspace>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(results_reports PROPERTIES TIMEOUT 300)

# Hardening end to end: folder locks, full disks, torn checkpoints, resume checks, bounds.
add_test(NAME hardening_checks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening_test.sh $<TARGET_FILE:obspace>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(hardening_checks PROPERTIES TIMEOUT 600)

# The statistics behind docs/reproduction.md's verdicts regenerate from the committed CSVs.
add_test(NAME claim_stats COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/claim_stats_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME readme_layout COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_layout_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME parity_stats COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parity_stats_test.sh ${PROJECT_SOURCE_DIR})
# Every committed experiment file reads and expands (--dry-run).
add_test(NAME experiment_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiment_files_test.sh $<TARGET_FILE:obspace>
         ${PROJECT_SOURCE_DIR})
# docs/search.md's one-run benchmark tables regenerate from the committed records.
add_test(NAME one_run_benchmark COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/one_run_benchmark_test.sh $<TARGET_FILE:obspace>
         ${PROJECT_SOURCE_DIR})

# Hardening, round two: names from files stay out of paths, bounded numbers,
# a task file's own presets everywhere, validation before any folder, seeds.
add_test(NAME hardening2_checks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening2_test.sh $<TARGET_FILE:obspace>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(hardening2_checks PROPERTIES TIMEOUT 600)

# The Python package (python/tests): the Gymnasium API contract, values,
# layout, results loading; gymnasium's check_env when it is installed.
if(OBSPACE_BUILD_PYTHON)
  # With .venv's Python when scripts/setup.sh made it (gymnasium,
  # stable-baselines3, mujoco: their tests skip, saying so, without it).
  add_test(NAME python_tests COMMAND sh -c "py=${PROJECT_SOURCE_DIR}/.venv/bin/python; [ -x \"$py\" ] || py=${Python_EXECUTABLE}; echo \"python_tests with $py\"; exec \"$py\" -m unittest discover -s ${PROJECT_SOURCE_DIR}/python/tests -v")
  set_tests_properties(python_tests PROPERTIES TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OBSPACE_BIN=$<TARGET_FILE:obspace>;OPENBLAS_NUM_THREADS=1;OMP_NUM_THREADS=1")
endif()
