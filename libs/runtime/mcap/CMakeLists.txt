# MCAP writer, reader, recovery and `gnc bag info` text (host only: zstd and lz4 from Debian).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
add_library(gnc_mcap STATIC
  src/compression.cpp
  src/crc32.cpp
  src/data_scanner.cpp
  src/info.cpp
  src/input_file.cpp
  src/message_stream.cpp
  src/metadata.cpp
  src/output_file.cpp
  src/reader.cpp
  src/record_codec.cpp
  src/recover.cpp
  src/salvage.cpp
  src/summary.cpp
  src/writer.cpp)
target_include_directories(gnc_mcap PUBLIC include PRIVATE src)
target_link_libraries(gnc_mcap PUBLIC gnc_input_file PRIVATE PkgConfig::ZSTD PkgConfig::LZ4)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_mcap)
