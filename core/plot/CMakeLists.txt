target_sources(finlab_core PRIVATE plot_history.cpp decimation.cpp window_stats.cpp minmax_pyramid.cpp)
target_sources(finlab_core PRIVATE series_overlay.cpp)
