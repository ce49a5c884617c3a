name: x
kernel: { max_chain_iterations: 1e300 }
