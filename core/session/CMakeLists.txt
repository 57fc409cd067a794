target_sources(finlab_core PRIVATE rig_session.cpp acquisition_thread.cpp session_recorder.cpp
  session_folder.cpp output_lock.cpp system_info.cpp)
# Past sessions read from their folders: kind, status, metadata, fin table, report content.
target_sources(finlab_core PRIVATE session_info.cpp fin_note.cpp fin_comparison.cpp session_report.cpp)
