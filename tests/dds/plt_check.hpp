#pragma once
// Checks for the definitions that common/dds links into every executable to stand in for one
// of Fast DDS 2.9's functions (src/fastdds_thread_id_cache.cpp,
// src/fastdds_security_match_lock.cpp): the dynamic linker must bind the library's calls to them,
// which needs the library to call the function through its PLT and the global lookup to find this
// executable's copy first.
#include <dlfcn.h>
#include <elf.h>
#include <link.h>

#include <cstring>

namespace usv::testing {

struct PltCheck {
  bool found_library = false;
  bool symbolic = false;       // DT_SYMBOLIC or DF_SYMBOLIC: its own calls bind to its own copy
  bool has_jump_slot = false;  // a PLT relocation for the symbol
};

namespace detail {
struct PltQuery {
  const char* library;
  const char* symbol;
  PltCheck result;
};

inline int inspect_plt(struct dl_phdr_info* object, size_t, void* data) {
  auto& query = *static_cast<PltQuery*>(data);
  auto& check = query.result;
  if (!object->dlpi_name || !std::strstr(object->dlpi_name, query.library)) return 0;
  check.found_library = true;
  const ElfW(Dyn)* dynamic = nullptr;
  for (int i = 0; i < object->dlpi_phnum; ++i) {
    if (object->dlpi_phdr[i].p_type == PT_DYNAMIC) {
      dynamic =
          reinterpret_cast<const ElfW(Dyn)*>(object->dlpi_addr + object->dlpi_phdr[i].p_vaddr);
    }
  }
  if (!dynamic) return 1;
  const ElfW(Rela)* jmprel = nullptr;
  std::size_t pltrelsz = 0;
  const ElfW(Sym)* symtab = nullptr;
  const char* strtab = nullptr;
  for (const ElfW(Dyn)* d = dynamic; d->d_tag != DT_NULL; ++d) {
    // glibc has already relocated these d_ptr entries to addresses.
    switch (d->d_tag) {
      case DT_JMPREL:
        jmprel = reinterpret_cast<const ElfW(Rela)*>(d->d_un.d_ptr);
        break;
      case DT_PLTRELSZ:
        pltrelsz = d->d_un.d_val;
        break;
      case DT_SYMTAB:
        symtab = reinterpret_cast<const ElfW(Sym)*>(d->d_un.d_ptr);
        break;
      case DT_STRTAB:
        strtab = reinterpret_cast<const char*>(d->d_un.d_ptr);
        break;
      case DT_SYMBOLIC:
        check.symbolic = true;
        break;
      case DT_FLAGS:
        check.symbolic = check.symbolic || (d->d_un.d_val & DF_SYMBOLIC);
        break;
      default:
        break;
    }
  }
  if (!jmprel || !symtab || !strtab) return 1;
  for (std::size_t i = 0; i < pltrelsz / sizeof(ElfW(Rela)); ++i) {
    const ElfW(Sym)& sym = symtab[ELF64_R_SYM(jmprel[i].r_info)];
    if (std::strcmp(strtab + sym.st_name, query.symbol) == 0) check.has_jump_slot = true;
  }
  return 1;
}
}  // namespace detail

// How the loaded `library` (a part of its file name) reaches `symbol`.
inline PltCheck check_plt(const char* library, const char* symbol) {
  detail::PltQuery query{library, symbol, {}};
  dl_iterate_phdr(detail::inspect_plt, &query);
  return query.result;
}

// Whether the global lookup (the one that binds the library's PLT) finds `symbol` in the object
// that holds `here`, i.e. this executable rather than the library.
inline bool resolves_into_object_of(const char* symbol, const void* here) {
  void* found = dlsym(RTLD_DEFAULT, symbol);
  Dl_info found_in{}, here_in{};
  return found != nullptr && dladdr(found, &found_in) != 0 && dladdr(here, &here_in) != 0 &&
         found_in.dli_fbase == here_in.dli_fbase;
}

}  // namespace usv::testing
