# expect: the seed list is empty
seeds: []
