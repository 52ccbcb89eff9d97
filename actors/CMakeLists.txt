# Simulator: Box2D world, TurtleBot3, LDS-01 lidar, maps. Box2D stays inside world.cc.
add_library(lsnav_sim STATIC
  sim/clearance_grid.cc
  sim/corridor.cc
  sim/detour_starts.cc
  sim/float_sort.cc
  sim/geodesic_field.cc
  sim/lidar.cc
  sim/map_geometry.cc
  sim/map_generator.cc
  sim/map_loader.cc
  sim/pose_sampler.cc
  sim/range_noise.cc
  sim/ray_caster.cc
  sim/svg_renderer.cc
  sim/trajectory_file.cc
  sim/world.cc)
target_link_libraries(lsnav_sim PUBLIC lsnav_common Eigen3::Eigen PRIVATE box2d::box2d)

# Localisation: occupancy grid, Hector-style scan matcher, eq. 7 covariance, demo tools.
add_library(lsnav_slam STATIC
  slam/detection_metrics.cc
  slam/drift_label.cc
  slam/loc_demo.cc
  slam/localisation_drive.cc
  slam/degenerate_remap.cc
  slam/localiser.cc
  slam/lost_detector.cc
  slam/occupancy_grid.cc
  slam/point_to_line.cc
  slam/pose_covariance.cc
  slam/scan_localisability.cc
  slam/scan_matcher.cc
  slam/scripted_robot.cc
  slam/waypoint_driver.cc)
target_link_libraries(lsnav_slam PUBLIC lsnav_sim lsnav_common Eigen3::Eigen)

lsnav_add_test(slam_test
  SOURCES slam/occupancy_grid_test.cc slam/point_to_line_test.cc slam/pose_covariance_test.cc
          slam/scan_matcher_test.cc slam/lost_detector_test.cc slam/drift_label_test.cc
          slam/detection_metrics_test.cc slam/degenerate_remap_test.cc slam/scan_localisability_test.cc
          slam/localiser_test.cc
  LIBS lsnav_slam LABELS sanitize)

# The navigation task: eq. 8 rewards, outcomes, observations from the estimated pose.
add_library(lsnav_env STATIC
  env/baseline_policies.cc
  env/health_calibration.cc
  env/health_drive.cc
  env/health_map.cc
  env/nav_env.cc
  env/cell_rule_cache.cc
  env/nav_map.cc
  env/observation.cc
  env/rollout.cc)
target_link_libraries(lsnav_env PUBLIC lsnav_slam lsnav_sim lsnav_common)

lsnav_add_test(env_test SOURCES env/cell_rule_cache_test.cc env/nav_env_test.cc env/nav_map_test.cc env/health_drive_test.cc LIBS lsnav_env LABELS sanitize)

# The actor side of training: the Eigen policy stepping environments into sequences.
add_library(lsnav_actor STATIC
  actor/actor_loop.cc
  actor/distributed_actor.cc
  actor/env_runner.cc
  actor/auto_actor_id.cc
  actor/exploration.cc
  actor/greedy_q_policy.cc
  actor/sequence_backlog.cc)
target_link_libraries(lsnav_actor PUBLIC lsnav_env lsnav_common PRIVATE lsnav_transport)

lsnav_add_test(actor_test SOURCES actor/actor_loop_test.cc actor/env_runner_test.cc actor/exploration_test.cc actor/auto_actor_id_test.cc actor/sequence_backlog_test.cc LIBS lsnav_actor LABELS sanitize)

lsnav_add_test(sim_test
  SOURCES sim/clearance_grid_test.cc sim/detour_starts_test.cc sim/float_sort_test.cc sim/geodesic_field_test.cc sim/lidar_test.cc sim/map_generator_test.cc sim/map_loader_test.cc
          sim/pose_sampler_test.cc sim/ray_caster_test.cc sim/svg_renderer_test.cc
          sim/trajectory_file_test.cc sim/world_test.cc
  LIBS lsnav_sim LABELS sanitize)

add_executable(lsnav-actor actor_main.cc)
target_link_libraries(lsnav-actor PRIVATE lsnav_actor lsnav_common)

# Benchmarks, beside what they measure but outside the production libraries: only
# `lsnav bench` links them.
add_library(lsnav_actors_bench STATIC sim/sim_benchmark.cc slam/scanmatch_benchmark.cc env/env_benchmark.cc
  env/map_benchmark.cc)
target_link_libraries(lsnav_actors_bench PUBLIC lsnav_env lsnav_slam lsnav_sim lsnav_common)
