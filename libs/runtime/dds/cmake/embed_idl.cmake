# Writes OUT: a C++ file defining gnc::dds::detail::kIdlTexts[], the text of IDL_DIR/<t>.idl
# for each t in TOPICS (comma-separated), in order (the gnc::msg::Topic order).
set(body "// Generated from idl/*.idl by libs/runtime/dds/cmake/embed_idl.cmake. Do not edit.\n")
string(APPEND body "namespace gnc::dds::detail {\nextern const char* const kIdlTexts[] = {\n")
string(REPLACE "," ";" topics "${TOPICS}")
foreach(t ${topics})
  file(READ ${IDL_DIR}/${t}.idl text)
  string(APPEND body "R\"gncidl(${text})gncidl\",\n")
endforeach()
string(APPEND body "};\n}  // namespace gnc::dds::detail\n")
file(WRITE ${OUT}.tmp "${body}")
file(RENAME ${OUT}.tmp ${OUT})
