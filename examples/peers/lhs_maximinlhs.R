# Peer for the sfdopt LHS benchmark: R lhs::maximinLHS (defaults: method
# "build", optimize.on "grid"), 80 x 3 and 1000 x 10, seeds 1..5. Its points
# are moved to their strata's centres, (floor(n u) + 0.5) / n, so that they
# are measured as sfdopt's centred designs are; the minimum pairwise
# Euclidean distance and phi_50 in the unit cube, and the wall time. JSON on
# stdout.
#
#     Rscript examples/peers/lhs_maximinlhs.R [seeds]
suppressMessages(library(lhs))
args <- commandArgs(trailingOnly = TRUE)
seeds <- if (length(args) > 0) as.integer(args[1]) else 5L

criteria <- function(x, p = 50) {
  d <- as.vector(dist(x))
  m <- min(d)
  c(m, sum((m / d)^p)^(1 / p) / m)
}

fmt_case <- function(n, k) {
  runs <- character(0)
  dm <- numeric(0); ph <- numeric(0); sec <- numeric(0)
  for (s in seq_len(seeds)) {
    set.seed(s)
    t0 <- proc.time()[["elapsed"]]
    u <- maximinLHS(n, k)
    t <- proc.time()[["elapsed"]] - t0
    x <- (floor(n * u) + 0.5) / n
    cr <- criteria(x)
    dm <- c(dm, cr[1]); ph <- c(ph, cr[2]); sec <- c(sec, t)
    runs <- c(runs, sprintf('{"seed": %d, "min_distance": %.6f, "phi_p": %.6f, "seconds": %.4f}',
                            s, cr[1], cr[2], t))
  }
  sprintf(paste0('{"n": %d, "d": %d, "runs": [%s], "median_min_distance": %.6f, ',
                 '"median_phi_p": %.6f, "median_seconds": %.4f}'),
          n, k, paste(runs, collapse = ", "), median(dm), median(ph), median(sec))
}

cat(sprintf('{"library": "R lhs %s", "method": "maximinLHS(n, k), centred", "cases": [%s, %s]}\n',
            as.character(packageVersion("lhs")), fmt_case(80, 3), fmt_case(1000, 10)))
