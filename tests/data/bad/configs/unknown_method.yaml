# expect: got dqn
method: dqn
