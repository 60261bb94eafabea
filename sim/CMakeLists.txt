# The collective-transport simulator (SPEC §7–§11): Box2D world, sensing, messages,
# negotiation, fitness, scenario files, traces. Depends on bt/nodes, not on XML trees.
add_library(swarmbt_sim box2d_timer.cpp evaluation.cpp flooded_agreement.cpp kinematics.cpp load_geometry.cpp message_channel.cpp model_settings.cpp noise_model.cpp
            number_format.cpp placement.cpp scenario.cpp scenario_generation.cpp spatial_grid.cpp task_objective.cpp
            trace.cpp tree_log.cpp tree_log_json.cpp tree_log_groot.cpp world.cpp world_agreement.cpp world_free_flight.cpp world_noise.cpp world_model.cpp world_respawn.cpp world_sensing.cpp)
target_link_libraries(swarmbt_sim PUBLIC swarmbt_nodes swarmbt_bt PRIVATE box2d::box2d Eigen3::Eigen
                      tinyxml2::tinyxml2 Threads::Threads)
swarmbt_public(swarmbt_sim sim evaluation.h model_settings.h noise_model.h scenario.h stage_times.h task_objective.h trace.h)
