/* libsfdopt — symbol export and deprecation macros, its own (libsfdopt needs
 * nothing of librotorsfd, as zstd's zdict.h has its own ZDICTLIB_API).
 *
 * The library is built with -fvisibility=hidden; only declarations marked
 * SFDOPT_API are exported (and the linker version script checks the prefix a
 * second time). Consumers need not define anything; a Windows consumer of
 * the static library defines SFDOPT_STATIC. */
#ifndef SFDOPT_EXPORT_H
#define SFDOPT_EXPORT_H

#if defined(_WIN32) && !defined(SFDOPT_STATIC)
#  if defined(SFDOPT_BUILDING)
#    define SFDOPT_API __declspec(dllexport)
#  else
#    define SFDOPT_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define SFDOPT_API __attribute__((visibility("default")))
#else
#  define SFDOPT_API
#endif

/* SFDOPT_DEPRECATED("use sfdopt_x") before a declaration: an old name kept
 * through 0.x (still exported, same behaviour); calls to it warn. */
#if defined(__clang__) || \
    (defined(__GNUC__) && (__GNUC__ > 4 || (__GNUC__ == 4 && __GNUC_MINOR__ >= 5)))
#  define SFDOPT_DEPRECATED(msg) __attribute__((deprecated(msg)))
#elif defined(_MSC_VER)
#  define SFDOPT_DEPRECATED(msg) __declspec(deprecated(msg))
#else
#  define SFDOPT_DEPRECATED(msg)
#endif

/* The same for an enumerator (after its name), where compilers accept it:
 * GCC from 6, Clang. */
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 6)
#  define SFDOPT_DEPRECATED_ENUMERATOR(msg) __attribute__((deprecated(msg)))
#else
#  define SFDOPT_DEPRECATED_ENUMERATOR(msg)
#endif

#ifdef __cplusplus
#  define SFDOPT_EXTERN_C_BEGIN extern "C" {
#  define SFDOPT_EXTERN_C_END }
#else
#  define SFDOPT_EXTERN_C_BEGIN
#  define SFDOPT_EXTERN_C_END
#endif

#endif /* SFDOPT_EXPORT_H */
