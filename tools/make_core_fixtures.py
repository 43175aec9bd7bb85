#!/usr/bin/python3
"""Writes tests/fixtures/core/torch_reference.safetensors: PyTorch's answers that the core
tests compare against (run with Debian's interpreter: /usr/bin/python3 tools/make_core_fixtures.py).

Contents (all float32):
  adam.*      a small least-squares problem (Linear 4->3, MSE) trained 8 steps with
              torch.optim.Adam(lr 0.05, betas (0.5, 0.999), eps 1e-8) and MultiStepLR
              (milestones [3, 6], gamma 0.5): the inputs, the initial parameters and the
              parameters after every step (adam.w.step<k>, adam.b.step<k>).
  ops.*       inputs and torch's outputs and input gradients (of sum(out * probe)) for
              core's gelu, softmax and log_softmax (tests/core/torch_ops_test.cpp) and the
              model's fused layer_norm (shared and per-joint γ, β) and bce_with_logits
              against a constant label, real (1) or fake (0), whose scalar output has
              shape () as the model's losses (tests/model/torch_ops_test.cpp).
The entries are drawn in a fixed order from one seed: add new ones at the end, so that
regenerating leaves the existing ones byte for byte.
"""
import json
import os
import struct

import numpy as np
import torch
import torch.nn.functional as F

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "fixtures", "core",
                   "torch_reference.safetensors")


def save(path, tensors, metadata):
    header, blobs, off = {"__metadata__": metadata}, [], 0
    for name in sorted(tensors):
        b = np.ascontiguousarray(tensors[name].detach().numpy(), dtype="<f4").tobytes()
        header[name] = {"dtype": "F32", "shape": list(tensors[name].shape), "data_offsets": [off, off + len(b)]}
        blobs.append(b)
        off += len(b)
    h = json.dumps(header, separators=(",", ":")).encode()
    h += b" " * (-len(h) % 8)
    with open(path + ".tmp", "wb") as f:
        f.write(struct.pack("<Q", len(h)) + h + b"".join(blobs))
    os.replace(path + ".tmp", path)


def main():
    torch.manual_seed(0)
    t = {}
    # ---- Adam on a small least-squares problem
    x = torch.randn(6, 4)
    y = torch.randn(6, 3)
    w = torch.randn(3, 4, requires_grad=True)
    b = torch.randn(3, requires_grad=True)
    t.update({"adam.x": x, "adam.y": y, "adam.w.init": w.detach().clone(), "adam.b.init": b.detach().clone()})
    opt = torch.optim.Adam([w, b], lr=0.05, betas=(0.5, 0.999), eps=1e-8)
    sched = torch.optim.lr_scheduler.MultiStepLR(opt, milestones=[3, 6], gamma=0.5)
    for k in range(1, 9):
        opt.zero_grad()
        F.mse_loss(F.linear(x, w, b), y).backward()
        opt.step()
        sched.step()
        t["adam.w.step%d" % k] = w.detach().clone()
        t["adam.b.step%d" % k] = b.detach().clone()

    # ---- ops against torch: out and d(sum(out * probe))/d inputs
    def record(name, fn, *inputs):
        ins = [i.clone().requires_grad_() for i in inputs]
        out = fn(*ins)
        probe = torch.randn(out.shape)
        (out * probe).sum().backward()
        t["ops.%s.out" % name] = out.detach()
        t["ops.%s.probe" % name] = probe
        for k, i in enumerate(ins):
            t["ops.%s.in%d" % (name, k)] = i.detach()
            t["ops.%s.grad%d" % (name, k)] = i.grad

    record("gelu", F.gelu, torch.randn(5, 7) * 2)
    record("layer_norm", lambda a, g, bb: F.layer_norm(a, (6,), g, bb, 1e-5), torch.randn(4, 3, 6) * 3 + 1,
           torch.randn(6), torch.randn(6))
    record("softmax", lambda a: F.softmax(a, -1), torch.randn(3, 4, 9) * 3)
    record("log_softmax", lambda a: F.log_softmax(a, -1), torch.randn(3, 9) * 3)
    ones, zeros = torch.ones(8), torch.zeros(8)
    record("bce_real", lambda z: F.binary_cross_entropy_with_logits(z, ones), torch.randn(8) * 8)
    record("bce_fake", lambda z: F.binary_cross_entropy_with_logits(z, zeros), torch.randn(8) * 8)
    record("layer_norm_joint", lambda a, g, bb: F.layer_norm(a, (6,)) * g.unsqueeze(1) + bb.unsqueeze(1),
           torch.randn(3, 4, 6) * 3 + 1, torch.randn(3, 6), torch.randn(3, 6))
    save(OUT, t, {"generator": "tools/make_core_fixtures.py", "torch": torch.__version__})


if __name__ == "__main__":
    main()
