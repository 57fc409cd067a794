target_sources(finlab_core PRIVATE csv_writer.cpp csv_table.cpp sample_csv.cpp json_file.cpp)
