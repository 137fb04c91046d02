name: fast-search-idp
scale: 1
source: experiments/fast_search_idp.yaml
