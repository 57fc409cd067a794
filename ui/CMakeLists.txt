# libfinlab_ui: Qt Widgets + Qt Charts on top of core. No device or math code here.
add_library(finlab_ui STATIC
  main_window.cpp dock_scroll_area.h screen_fit.h rig_panel.cpp tail_panel.cpp tow_controls.cpp recording_panel.cpp plots_panel.cpp stats_panel.cpp
  session_status_bar.cpp export_dialog.cpp language.cpp
  plot/chart_view.cpp plot/nice_axis.cpp plot/plot_view.cpp plot/polar_view.cpp
  main_window_analysis.cpp models/model_view.cpp models/static_model_page.cpp models/step_model_page.cpp
  tuning/tuning_panel.cpp tuning/run_comparison.cpp tuning/rig_run_box.cpp
  plot/data_chart_view.cpp
  sessions/sessions_browser.cpp sessions/fin_comparison_view.cpp sessions/sessions_window.cpp sessions/report_pdf.cpp
  plot/scatter_view.cpp wizards/heatmap_view.cpp wizards/experiments_menu.cpp wizards/sweep_wizard.cpp
  wizards/sweep_plan_page.cpp wizards/sweep_preview_page.cpp wizards/sweep_run_page.cpp wizards/outage_text.cpp wizards/run_folder.cpp wizards/sweep_results_page.cpp
  wizards/profile_wizard.cpp wizards/profile_params_page.cpp wizards/profile_run_page.cpp wizards/profile_result_page.cpp
  ${PROJECT_SOURCE_DIR}/resources/finlab.qrc)
target_include_directories(finlab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(finlab_ui PUBLIC finlab_core Qt6::Widgets Qt6::Charts Qt6::Svg)

# English is the source language (finlab_en.ts repeats the source strings); Spanish is complete.
# Both are compiled to .qm and embedded under :/i18n/.
qt_add_translations(finlab_ui
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/finlab_en.ts ${PROJECT_SOURCE_DIR}/translations/finlab_es.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete)
