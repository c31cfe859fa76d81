# expect: unknown key 'learning_rate'
method: ilpo
learning_rate: 0.1
