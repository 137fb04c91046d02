name: corruption-idp
scale: 1
source: experiments/corruption_idp.yaml
