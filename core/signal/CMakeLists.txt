target_sources(finlab_core PRIVATE waveform.cpp)
