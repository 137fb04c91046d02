name: repro-parity-bf16
scale: 1
source: experiments/repro/parity_bf16.yaml
gemm: onednn
