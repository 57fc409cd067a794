target_sources(finlab_core PRIVATE
  rig_limits.cpp tow.cpp wrench_encoding.cpp force_mapping.cpp pipeline.cpp acquisition.cpp rig_spec.cpp
  sim/fin_preset.cpp sim/tank_model.cpp sim/sim_rig.cpp)
