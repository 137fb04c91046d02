name: repro-idp-lr3e-4
scale: 1
source: experiments/repro/idp_lr3e-4.yaml
