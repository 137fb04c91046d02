name: repro-idp-lr1e-3
scale: 1
source: experiments/repro/idp_lr1e-3.yaml
