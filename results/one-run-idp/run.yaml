name: one-run-idp
scale: 1
source: experiments/one_run/idp.yaml
gemm: onednn
