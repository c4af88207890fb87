"""Design: robust stability of interval and affine families (Kharitonov, the edge
theorem), PID stabilising sets and root loci."""
