# expect: no such checkpoint file
# names: /nonexistent/ilpo_step1.pt
ilpo:
  step1_checkpoint: /nonexistent/ilpo_step1.pt
