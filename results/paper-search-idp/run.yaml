name: paper-search-idp
scale: 1
source: experiments/paper_search_idp.yaml
