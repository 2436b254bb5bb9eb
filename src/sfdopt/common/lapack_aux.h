/* LAPACK auxiliary routines that lapack.h declares no prototype for: the
 * unblocked triangular inverse (dtrti2) and product U U^T / L^T L (dlauu2).
 * OpenBLAS runs both on one thread at any size, so their bits never depend
 * on OPENBLAS_NUM_THREADS (docs/api-conventions.md, "Random numbers and
 * reproducibility"). */
#ifndef SFDOPT_LAPACK_AUX_H
#define SFDOPT_LAPACK_AUX_H

#include <stddef.h>

#include <lapacke.h>

#define sfdopt_lapack_dtrti2_base LAPACK_GLOBAL(dtrti2, DTRTI2)
void sfdopt_lapack_dtrti2_base(const char *uplo, const char *diag, const lapack_int *n,
                               double *a, const lapack_int *lda, lapack_int *info
#ifdef LAPACK_FORTRAN_STRLEN_END
                               , size_t uplo_len, size_t diag_len
#endif
);
#define sfdopt_lapack_dlauu2_base LAPACK_GLOBAL(dlauu2, DLAUU2)
void sfdopt_lapack_dlauu2_base(const char *uplo, const lapack_int *n, double *a,
                               const lapack_int *lda, lapack_int *info
#ifdef LAPACK_FORTRAN_STRLEN_END
                               , size_t uplo_len
#endif
);
#ifdef LAPACK_FORTRAN_STRLEN_END
#define sfdopt_lapack_dtrti2(...) sfdopt_lapack_dtrti2_base(__VA_ARGS__, 1, 1)
#define sfdopt_lapack_dlauu2(...) sfdopt_lapack_dlauu2_base(__VA_ARGS__, 1)
#else
#define sfdopt_lapack_dtrti2(...) sfdopt_lapack_dtrti2_base(__VA_ARGS__)
#define sfdopt_lapack_dlauu2(...) sfdopt_lapack_dlauu2_base(__VA_ARGS__)
#endif

#endif /* SFDOPT_LAPACK_AUX_H */
