"""Compares every tensor (parameters, optimiser moments, generator states) of two gin
checkpoints' agent.pt: python3 compare_checkpoints.py A/agent.pt B/agent.pt. Needs Debian's
python3-torch (/usr/bin/python3). Prints how many tensors are bit-identical."""
import sys, torch
def tensors(path):
    m = torch.jit.load(path, map_location='cpu')
    out = {}
    def walk(mod, prefix):
        for name, t in mod.named_parameters(recurse=False): out[prefix+name] = t.detach()
        for name, t in mod.named_buffers(recurse=False): out[prefix+name] = t.detach()
        for name, sub in mod.named_children(): walk(sub, prefix+name+'.')
    walk(m, '')
    return out
a, b = tensors(sys.argv[1]), tensors(sys.argv[2])
assert a.keys() == b.keys(), 'different tensor names'
diff = [k for k in a if not torch.equal(a[k], b[k])]
print(f'{len(a)} tensors, {sum(t.numel() for t in a.values())} values; bit-identical: {len(a)-len(diff)}; different: {len(diff)}')
for k in diff[:5]: print('  differs:', k, float((a[k]-b[k]).abs().max()))
