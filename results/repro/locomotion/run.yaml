name: repro-locomotion
scale: 1
source: experiments/repro/locomotion.yaml
gemm: openblas
