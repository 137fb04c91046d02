name: one-run-hopper
scale: 1
source: experiments/one_run/hopper.yaml
gemm: onednn
