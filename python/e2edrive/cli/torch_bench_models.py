"""The paper's CNN and CNN-LSTM in PyTorch for `./e2e bench train|infer --vs-torch`: the same
layers, input handling (crop, x / 255 - 0.5, channels-last flatten order), loss and optimiser
(Adam, MSE) as e2edrive's built-in models, written as a PyTorch user would (NCHW convolutions,
torch.optim.Adam). Imported only when --vs-torch is given."""
import torch
from torch import nn
from torch.nn import functional as F

CONVS = [(3, 24, 5, 2), (24, 36, 5, 2), (36, 48, 5, 2), (48, 64, 3, 2), (64, 64, 3, 1),
         (64, 64, 3, 1)]


class Features(nn.Module):
    """uint8 (N, 180, 300, 3) and (N, 7) -> (N, 775)."""

    def __init__(self):
        super().__init__()
        self.convs = nn.ModuleList(nn.Conv2d(i, o, k, s) for i, o, k, s in CONVS)

    def forward(self, images, features):
        x = images[:, 70:].permute(0, 3, 1, 2).float() / 255.0 - 0.5
        for conv in self.convs:
            x = F.relu(conv(x))
        return torch.cat([x.permute(0, 2, 3, 1).flatten(1), features], 1)


class Cnn(nn.Module):
    def __init__(self):
        super().__init__()
        self.features = Features()
        self.dense = nn.ModuleList([nn.Linear(775, 100), nn.Linear(100, 50), nn.Linear(50, 10)])
        self.out = nn.Linear(10, 3)

    def forward(self, images, features):
        z = self.features(images, features)
        for d in self.dense:
            z = F.relu(d(z))
        return self.out(z)


class CnnLstm(nn.Module):
    """images (N, 5, 180, 300, 3), features (N, 5, 7)."""

    def __init__(self):
        super().__init__()
        self.features = Features()
        self.dense = nn.Linear(775, 100)
        self.lstm = nn.LSTM(100, 10, batch_first=True)
        self.out = nn.Linear(10, 3)

    def forward(self, images, features):
        n, steps = images.shape[:2]
        z = self.features(images.reshape((n * steps,) + images.shape[2:]),
                          features.reshape(n * steps, -1))
        z = self.dense(z).reshape(n, steps, 100)
        return self.out(self.lstm(z)[0][:, -1])


def build(name, threads):
    torch.set_num_threads(threads)
    model = Cnn() if name == 'cnn' else CnnLstm()
    optimiser = torch.optim.Adam(model.parameters(), lr=1e-3, betas=(0.9, 0.999), eps=1e-7)
    return model, optimiser


def train_step(model, optimiser, images, features, targets):
    optimiser.zero_grad(set_to_none=True)
    loss = F.mse_loss(model(images, features), targets)
    loss.backward()
    optimiser.step()
    return loss.item()
