// The sanitizers' default options of a SWELLCHECK_SANITIZE build, compiled
// into every executable (SwellcheckTargets.cmake); the environment's
// ASAN_OPTIONS, LSAN_OPTIONS and UBSAN_OPTIONS still override them.
extern "C"
{
  const char *__asan_default_options()
  {
    return "detect_leaks=1";
  }

  const char *__lsan_default_options()
  {
    return "suppressions=" SWELLCHECK_LSAN_SUPPRESSIONS;
  }

  const char *__ubsan_default_options()
  {
    return "print_stacktrace=1:halt_on_error=1";
  }
}
