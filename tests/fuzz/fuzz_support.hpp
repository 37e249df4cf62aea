#pragma once
// Shared by the libFuzzer targets of tests/fuzz/: the exception policy and a scratch folder for
// the loaders that read files.
//
// Policy: a loader may refuse an input only with heli::config::ConfigError (its message names
// the file, the field, the value and what is accepted; the tools print it and exit 1). Any other
// exception that leaves a loader is a finding: the tools would print a bare library message
// ("bad conversion") without the file or the field. fail() aborts, so libFuzzer records the
// input as a crash like a sanitizer report.
#include <cxxabi.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <typeinfo>

#include "heli/config/yaml_reader.hpp"

namespace heli::fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "heli fuzz finding: %s\n", what);
  std::abort();
}

inline void require(bool ok, const char* what) {
  if (!ok) fail(what);
}

/// Runs `f`; ConfigError is the accepted refusal, anything else aborts with its type and text.
template <typename F>
void config_errors_only(F&& f) {
  try {
    f();
  } catch (const config::ConfigError&) {
  } catch (const std::exception& e) {
    int status = 0;
    std::unique_ptr<char, decltype(&std::free)> name(
        abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status), &std::free);
    const std::string msg = std::string("exception other than ConfigError escaped: ") +
                            (status == 0 ? name.get() : typeid(e).name()) + ": " + e.what();
    fail(msg.c_str());
  }
}

/// A private folder laid out like deploy/ so that the relative references of the shipped files
/// resolve (a scenario's `../config/helicopter/xcell60.yaml`, a study's `../scenarios/...`):
/// <dir>/config and <dir>/scenarios link to the real ones. Removed at exit.
class Scratch {
 public:
  static Scratch& instance() {
    static Scratch s;
    return s;
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  /// Writes the fuzz input to <dir>/<folder>/<name> and returns that path.
  std::string write(const std::string& folder, const std::string& name, const std::uint8_t* data,
                    std::size_t size) const {
    const std::filesystem::path p = dir_ / folder / name;
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    require(static_cast<bool>(out), "cannot write the scratch input file");
    return p.string();
  }

 private:
  Scratch() {
    namespace fs = std::filesystem;
    std::string tmpl = (fs::temp_directory_path() / "heli-fuzz-XXXXXX").string();
    require(mkdtemp(tmpl.data()) != nullptr, "mkdtemp failed");
    dir_ = tmpl;
    const fs::path deploy = HELI_DEPLOY_DIR;
    fs::create_directory_symlink(deploy / "config", dir_ / "config");
    fs::create_directory_symlink(deploy / "scenarios", dir_ / "scenarios");
    for (const char* sub : {"study", "input"}) fs::create_directory(dir_ / sub);
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);  // removes the links, never their targets
  }
  std::filesystem::path dir_;
};

}  // namespace heli::fuzz
