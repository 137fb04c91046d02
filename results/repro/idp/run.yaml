name: repro-idp
scale: 1
source: experiments/repro/idp.yaml
