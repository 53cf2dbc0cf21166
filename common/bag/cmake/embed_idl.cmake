# Writes OUT: a C++ table of every IDL file under ROOT ("pkg/msg/Name" -> text), so the
# recorder can write omgidl schemas for our types without the source tree at run time.
file(GLOB_RECURSE idl_files RELATIVE "${ROOT}" "${ROOT}/*.idl")
list(SORT idl_files)
set(body "")
foreach(rel IN LISTS idl_files)
  file(READ "${ROOT}/${rel}" text)
  string(REGEX REPLACE "\\.idl$" "" key "${rel}")
  string(APPEND body "    {\"${key}\", R\"usvidl(${text})usvidl\"},\n")
endforeach()
file(WRITE "${OUT}.tmp"
  "// Generated from idl/ at build time by common/bag/cmake/embed_idl.cmake.\n"
  "#include <map>\n#include <string>\n"
  "namespace usv::bag::detail {\n"
  "const std::map<std::string, std::string>& embedded_idl() {\n"
  "  static const std::map<std::string, std::string> table = {\n${body}  };\n"
  "  return table;\n}\n}  // namespace usv::bag::detail\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
