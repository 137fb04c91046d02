name: repro-idp-mc-x
scale: 1
source: experiments/repro/idp_mc_x.yaml
