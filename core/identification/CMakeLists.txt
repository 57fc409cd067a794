target_sources(finlab_core PRIVATE
  regressor_terms.cpp static_model.cpp static_fit.cpp static_inverse.cpp
  fopdt_model.cpp fopdt_fit.cpp table_columns.cpp)
target_sources(finlab_core PRIVATE static_fit_input.cpp step_records.cpp)
