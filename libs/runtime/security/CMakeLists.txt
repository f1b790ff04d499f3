# DDS-Security keystores (host only; docs/security.md): a CA, identities (ECDSA P-256
# certificates issued by it), the signed governance and permissions documents of the builtin
# Fast DDS plugins, written with libcrypto; lasting keystores (gnc security init) and the
# ephemeral keystore of one launch, with the clean-up of those a killed launcher left.
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
find_package(nlohmann_json 3.10 REQUIRED)
add_library(gnc_security STATIC
  src/documents.cpp
  src/ephemeral_keystore.cpp
  src/keystore.cpp
  src/pki.cpp)
target_include_directories(gnc_security PUBLIC include PRIVATE src)
target_link_libraries(gnc_security PUBLIC gnc_dds PRIVATE OpenSSL::Crypto nlohmann_json::nlohmann_json)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_security)
