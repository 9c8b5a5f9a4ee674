# Catch2 v2 suites, one executable per module, one ctest test per TEST_CASE.
add_library(grasp_catch_main OBJECT catch_main.cc)
target_link_libraries(grasp_catch_main PUBLIC Catch2::Catch2)

# A test case that cannot run (../shared, a tool or a browser absent) prints "SKIPPED:" and its
# suite exits with 77 (tests/skip.h), which ctest shows as skipped; a part that cannot be checked
# prints "not checked:" and the test passes or fails on the rest.
function(grasp_add_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:grasp_catch_main>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    GRASP_SHARED_DIR="${GRASP_SHARED_DIR}"
    GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRASP_BINARY="$<TARGET_FILE:grasp>")
  catch_discover_tests(${name} TEST_PREFIX "${name}:"
    PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endfunction()

grasp_add_suite(common_tests
  SOURCES
    common/format_test.cc
    common/param_field_test.cc
  LIBS grasp::common)

grasp_add_suite(geometry_tests
  SOURCES
    geometry/convex_hull_test.cc
    geometry/mass_properties_test.cc
    geometry/mesh_check_test.cc
    geometry/mesh_edges_test.cc
    geometry/mesh_io_test.cc
    geometry/mesh_orientation_test.cc
    geometry/shapes_test.cc
    geometry/sphere_directions_test.cc
    geometry/vertex_cones_test.cc
  LIBS grasp::geometry)

grasp_add_suite(evaluator_tests
  SOURCES
    evaluator/contact_test.cc
    evaluator/disturbance_test.cc
    evaluator/evaluate_test.cc
    evaluator/exact_scores_test.cc
    evaluator/force_closure_test.cc
    evaluator/lp_reference_test.cc
    evaluator/object_model_test.cc
    evaluator/pad_contact_test.cc
    evaluator/pad_material_test.cc
    evaluator/paper_examples_test.cc
    evaluator/point_tree_test.cc
    evaluator/score_bound_test.cc
    evaluator/structured_hull_parts_test.cc
    evaluator/structured_hull_test.cc
    evaluator/structured_hull_stress_test.cc
    evaluator/surface_test.cc
    evaluator/wrench_hull_test.cc
  LIBS grasp::evaluator)

grasp_add_suite(gripper_tests
  SOURCES
    gripper/collision_test.cc
    gripper/forward_kinematics_test.cc
    gripper/gripper_drawing_test.cc
    gripper/gripper_geometry_test.cc
    gripper/gripper_summary_test.cc
    gripper/gripper_test.cc
    gripper/kinematic_gripper_test.cc
    gripper/kinematic_tree_test.cc
    gripper/tree_collision_test.cc
  LIBS grasp::gripper)

grasp_add_suite(planner_tests
  SOURCES
    planner/antipodal_sampler_test.cc
    planner/contact_patch_test.cc
    planner/contact_set_sampler_test.cc
    planner/grasp_collision_test.cc
    planner/kinematic_draw_test.cc
    planner/kinematic_motion_test.cc
    planner/kinematic_sampler_test.cc
    planner/multi_finger_sampler_test.cc
    planner/pad_patch_test.cc
    planner/pad_wrench_hull_test.cc
    planner/plan_lp_reference_test.cc
    planner/plan_params_test.cc
    planner/plan_test.cc
    planner/pose_grasps_test.cc
    planner/planner_model_test.cc
    planner/pose_distance_test.cc
    planner/random_test.cc
    planner/robust_score_test.cc
    planner/ray_caster_test.cc
    planner/surface_sampler_test.cc
  LIBS grasp::planner)

grasp_add_suite(database_tests
  SOURCES
    database/grasp_database_claims_test.cc
    database/grasp_database_test.cc
    database/merge_test.cc
    database/sha256_test.cc
    database/shard_test.cc
  LIBS grasp::database PkgConfig::SQLITE3)

grasp_add_suite(io_tests
  SOURCES
    io/acronym_file_test.cc
    io/contacts_file_test.cc
    io/document_reader_test.cc
    io/eval_batch_test.cc
    io/eval_json_test.cc
    io/gripper_yaml_test.cc
    io/json_test.cc
    io/masses_file_test.cc
    io/mesh_list_test.cc
    io/object_loader_test.cc
    io/plan_checks_test.cc
    io/plan_config_test.cc
    io/plan_document_test.cc
    io/pose_file_test.cc
    io/scene_file_test.cc
    io/ply_writer_test.cc
    io/staged_outputs_test.cc
    io/text_values_test.cc
    io/urdf_test.cc
    io/yaml_test.cc
    fuzz/fuzz_regression_test.cc
    fuzz/fuzz_targets.cc
  LIBS grasp::io grasp::validate yaml-cpp PkgConfig::GRASP_HDF5)

grasp_add_suite(report_tests
  SOURCES
    report/page_data_test.cc
  LIBS grasp::report)

grasp_add_suite(bench_tests
  SOURCES
    bench/pose_run_stats_test.cc
    bench/stats_test.cc
  LIBS grasp::bench)

grasp_add_suite(batch_tests
  SOURCES
    batch/build_database_test.cc
  LIBS grasp::batch)

grasp_add_suite(validate_tests
  SOURCES
    validate/further_pushes_test.cc
    validate/mjcf_scene_test.cc
    validate/tabletop_test.cc
    validate/validate_scene_test.cc
    validate/validate_test.cc
    validate/pad_contact_test.cc
  LIBS grasp::validate grasp::io)

grasp_add_suite(apps_tests
  SOURCES
    apps/cli_params_test.cc
    apps/grasp_bench_test.cc
    apps/grasp_db_test.cc
    apps/grasp_eval_poses_test.cc
    apps/grasp_eval_test.cc
    apps/grasp_gripper_test.cc
    apps/grasp_plan_scene_test.cc
    apps/grasp_plan_test.cc
    apps/grasp_plan_urdf_test.cc
    apps/grasp_report_test.cc
    apps/grasp_validate_test.cc
    apps/help_formatter_test.cc
    apps/help_markdown_test.cc
    apps/hostile_input_test.cc
  LIBS grasp::apps PkgConfig::SQLITE3)
add_dependencies(apps_tests grasp)

# module layering: no upward or sideways #include, no hidden third-party header in a public header
add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
# the checker itself must reject an upward include
add_test(NAME layering_rejects_upward_include
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering_fixture -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(layering_rejects_upward_include PROPERTIES PASS_REGULAR_EXPRESSION "geometry/bad.h.*includes evaluator/")
# ... and an include between modules of one level (report and bench are independent)
add_test(NAME layering_rejects_same_level_include
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering_fixture_same_level -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(layering_rejects_same_level_include PROPERTIES PASS_REGULAR_EXPRESSION "report/bad.h.*includes bench/")

# the installed package: tests/consumer built against it with find_package(grasp) and run
# (the README's library example); python_installed imports the installed Python module
set(GRASP_TEST_PREFIX ${CMAKE_BINARY_DIR}/install_test/prefix)
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${GRASP_TEST_PREFIX}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_BINARY_DIR}/install_test/consumer
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES FIXTURES_SETUP grasp_installed
                     PASS_REGULAR_EXPRESSION "box: ok, 416 hyperplanes.*install_consumer: ok")

# docs/: the option tables equal `grasp help --markdown` (scripts/update_docs.sh rewrites them;
# apps_tests checks that an edited table fails), and the mkdocs site builds with --strict
add_test(NAME docs_match_help
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/update_docs.sh --check $<TARGET_FILE:grasp>
          ${PROJECT_SOURCE_DIR}/docs)
find_program(GRASP_MKDOCS mkdocs)
if(GRASP_MKDOCS)
  add_test(NAME docs_site
    COMMAND ${GRASP_MKDOCS} build --strict --quiet --config-file ${PROJECT_SOURCE_DIR}/mkdocs.yml
            --site-dir ${CMAKE_BINARY_DIR}/docs_site)
else()
  # fails, not skipped: the docs must build wherever the tests run
  add_test(NAME docs_site
    COMMAND ${CMAKE_COMMAND} -E echo "docs_site: mkdocs not found (bash scripts/install_deps.sh)")
  set_tests_properties(docs_site PROPERTIES FAIL_REGULAR_EXPRESSION "not found")
endif()
# a real one-node Slurm cluster on this machine (scripts/cluster/slurm_local_test.sh, as root):
# installs slurm-wlm and munge when missing, runs the shipped array job (planning, then grasp
# validate per shard) and the merge, and compares the database with a one-machine build. It fails,
# never skips, when Slurm cannot be installed or started. 2 to 4 minutes; `ctest -L cluster`.
add_test(NAME slurm_local_test
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/cluster/slurm_local_test.sh)
set_tests_properties(slurm_local_test PROPERTIES LABELS cluster TIMEOUT 1500
  ENVIRONMENT "GRASP=$<TARGET_FILE:grasp>;SLURM_TEST_TIMEOUT=1200")
# ... and its database comparison (scripts/cluster/compare_databases.py), on small databases
if(EXISTS /usr/bin/python3)
  set(GRASP_CLUSTER_PYTHON /usr/bin/python3)
else()
  set(GRASP_CLUSTER_PYTHON python3)
endif()
add_test(NAME compare_databases
  COMMAND ${GRASP_CLUSTER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cluster/compare_databases_test.py
          $<TARGET_FILE:grasp> ${PROJECT_SOURCE_DIR})
set_tests_properties(compare_databases PROPERTIES LABELS cluster TIMEOUT 300)
# benchmarks/fidelity_table.py's statistics (Spearman, AUC, the stratified picks) against
# independent references; Python's standard library only, no grasp run.
add_test(NAME fidelity_table_self_test
  COMMAND ${GRASP_CLUSTER_PYTHON} ${PROJECT_SOURCE_DIR}/benchmarks/fidelity_table.py --self-test)
set_tests_properties(fidelity_table_self_test PROPERTIES TIMEOUT 60)
