name: corruption-hopper
scale: 1
source: experiments/corruption_hopper.yaml
