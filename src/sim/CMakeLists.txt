pcavr_module(sim
  SOURCES arm_chain_view.cpp arm_controller.cpp arm_model.cpp collision_prefilter.cpp arm_settings.cpp contact_free_steps.cpp contact_monitor.cpp ft_sensor.cpp model_cache.cpp physics_warnings.cpp rig.cpp tool_body.cpp
          tracking.cpp urdf_to_mjcf.cpp world.cpp
  DEPS pcavr::core mujoco::mujoco ${urdfdom_LIBRARIES} PkgConfig::TINYXML)
target_include_directories(pcavr_sim SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
