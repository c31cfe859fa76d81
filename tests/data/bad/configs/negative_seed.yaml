# expect: 'seeds'
seeds: [0, -1]
