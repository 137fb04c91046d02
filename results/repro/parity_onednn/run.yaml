name: repro-parity-onednn
scale: 1
source: experiments/repro/parity_onednn.yaml
gemm: onednn
