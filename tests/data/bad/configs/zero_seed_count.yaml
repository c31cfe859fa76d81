# expect: seed count
seeds: 0
