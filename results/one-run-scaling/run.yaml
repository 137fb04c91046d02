name: one-run-scaling
scale: 1
source: experiments/one_run/scaling.yaml
gemm: onednn
