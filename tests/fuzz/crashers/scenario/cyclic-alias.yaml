name: cyc
duration: &x [*x]
