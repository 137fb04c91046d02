name: repro-hopper
scale: 1
source: experiments/repro/hopper.yaml
gemm: openblas
