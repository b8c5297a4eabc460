# Called by conbe-bench-cognition: trains R's kohonen SOM on the same data, map size and number of
# updates, and reports the time of the som() call. Arguments: data.csv codes_out.csv rows cols rlen
args <- commandArgs(trailingOnly = TRUE)
suppressPackageStartupMessages(library(kohonen))
X <- as.matrix(read.csv(args[1], header = FALSE))
rows <- as.integer(args[3]); cols <- as.integer(args[4]); rlen <- as.integer(args[5])
set.seed(1)
g <- somgrid(xdim = cols, ydim = rows, topo = "rectangular", neighbourhood.fct = "gaussian")
t0 <- proc.time()
m <- som(X, grid = g, rlen = rlen, alpha = c(0.05, 0.01), mode = "online", keep.data = FALSE, cores = 1)
t1 <- proc.time()
# Unit k (0-based) of somgrid sits at x = k %% xdim, y = k %/% xdim: row-major like conbe's lattice.
write.table(m$codes[[1]], args[2], sep = ",", row.names = FALSE, col.names = FALSE)
d <- t1 - t0
cat(sprintf("KOHONEN wall_s=%.4f cpu_s=%.4f version=%s\n", d[["elapsed"]], d[["user.self"]] + d[["sys.self"]],
            as.character(packageVersion("kohonen"))))
