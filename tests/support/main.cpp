// Catch2 main for backend-generic tests: creates the backend named by SOLVO_TEST_BACKEND.
// A backend that is not usable here (CUDA without a GPU) makes the whole executable report
// itself skipped (exit code 77, which CTest shows as "Skipped") rather than pass quietly.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "backend_fixture.hpp"
#include "solvo/error.hpp"

namespace {
std::unique_ptr<solvo::Backend> g_backend;
std::unique_ptr<solvo::Backend> g_reference;

std::string env(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}
}  // namespace

namespace solvo::test {
Backend& backend() {
  return *g_backend;
}
Backend& reference() {
  return *g_reference;
}
bool backend_is_reference() {
  return g_backend->description() == g_reference->description();
}
}  // namespace solvo::test

int main(int argc, char** argv) {
  const std::string name = env("SOLVO_TEST_BACKEND", "openmp");
  solvo::BackendOptions options;
  options.threads = std::atoi(env("SOLVO_TEST_THREADS", "0").c_str());
  try {
    g_backend = solvo::make_backend(name, options);
  } catch (const solvo::BackendUnavailable& e) {
    std::printf("SKIPPED: backend '%s' is not usable here: %s\n", name.c_str(), e.what());
    return 77;
  }
  g_reference = solvo::make_backend("openmp", solvo::BackendOptions{1, 0});
  std::printf("backend under test: %s; reference: %s\n", g_backend->description().c_str(),
              g_reference->description().c_str());
  return Catch::Session().run(argc, argv);
}
