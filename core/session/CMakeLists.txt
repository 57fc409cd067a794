target_sources(finlab_core PRIVATE rig_session.cpp acquisition_thread.cpp session_recorder.cpp
  system_info.cpp)
