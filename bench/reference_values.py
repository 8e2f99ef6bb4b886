"""Reference values for crates/nn/tests/reference.rs (forward/backward of a fixed small
network, and the tanh-Gaussian log-prob). Run: python bench/reference_values.py"""
import torch

torch.set_default_dtype(torch.float64)
# Net 3 -> 4 (ReLU) -> 2 (identity), weights W[i,j] = 0.1*((i*3 + j*5) % 7) - 0.3, b[i] = 0.05*i - 0.1
def lin(o, n):
    W = torch.tensor([[0.1 * ((i * 3 + j * 5) % 7) - 0.3 for j in range(n)] for i in range(o)], requires_grad=True)
    b = torch.tensor([0.05 * i - 0.1 for i in range(o)], requires_grad=True)
    return W, b
W1, b1 = lin(4, 3)
W2, b2 = lin(2, 4)
x = torch.tensor([[0.5, -1.0, 2.0], [1.5, 0.25, -0.75]], requires_grad=True)
y = torch.relu(x @ W1.T + b1) @ W2.T + b2
c = torch.tensor([[1.0, -2.0], [0.5, 3.0]])
(y * c).sum().backward()
fmt = lambda t: ", ".join(f"{v:.9}" for v in t.detach().flatten().tolist())
print("y  =", fmt(y)); print("dW1=", fmt(W1.grad)); print("db1=", fmt(b1.grad))
print("dW2=", fmt(W2.grad)); print("db2=", fmt(b2.grad)); print("dx =", fmt(x.grad))

# tanh-Gaussian: mu, raw log-std h, noise eps; log-std squashed to [-5, 2] by tanh.
mu = torch.tensor([0.3, -1.2, 2.0]); h = torch.tensor([-0.5, 0.1, 1.5]); eps = torch.tensor([0.7, -1.1, 0.2])
ls = -5.0 + 0.5 * 7.0 * (torch.tanh(h) + 1.0)
u = mu + ls.exp() * eps
a = torch.tanh(u)
logp = torch.distributions.Normal(mu, ls.exp()).log_prob(u) - torch.log(1 - a * a)
print("a   =", fmt(a)); print("logp=", f"{logp.sum().item():.9}")
