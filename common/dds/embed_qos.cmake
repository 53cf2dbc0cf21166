file(READ "${IN}" xml)
file(WRITE "${OUT}" "// Generated from config/qos/usv_qos.xml at build time.\n"
  "namespace usv::dds { extern const char* const kEmbeddedQosXml; "
  "const char* const kEmbeddedQosXml = R\"usvqos(${xml})usvqos\"; }\n")
