/* rotorsfd — symbol export macros of librotorsfd (libsfdopt has its own,
 * rotorsfd/sfdopt/export.h).
 *
 * The library is built with -fvisibility=hidden; only declarations marked
 * RSFD_API are exported (and the linker version script checks the prefix a
 * second time). Consumers need not define anything. */
#ifndef ROTORSFD_EXPORT_H
#define ROTORSFD_EXPORT_H

#if defined(_WIN32) && !defined(RSFD_STATIC)
#  if defined(RSFD_BUILDING)
#    define RSFD_API __declspec(dllexport)
#  else
#    define RSFD_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define RSFD_API __attribute__((visibility("default")))
#else
#  define RSFD_API
#endif

/* RSFD_DEPRECATED("use rsfd_...") marks a name kept for compatibility
 * (docs/api-conventions.md, "Deprecated names"): it still works, and GCC and
 * Clang warn where it is used. */
#if defined(__GNUC__) && (__GNUC__ > 4 || (__GNUC__ == 4 && __GNUC_MINOR__ >= 5))
#  define RSFD_DEPRECATED(msg) __attribute__((deprecated(msg)))
#elif defined(__clang__)
#  define RSFD_DEPRECATED(msg) __attribute__((deprecated(msg)))
#else
#  define RSFD_DEPRECATED(msg)
#endif

#ifdef __cplusplus
#  define RSFD_EXTERN_C_BEGIN extern "C" {
#  define RSFD_EXTERN_C_END }
#else
#  define RSFD_EXTERN_C_BEGIN
#  define RSFD_EXTERN_C_END
#endif

#endif /* ROTORSFD_EXPORT_H */
