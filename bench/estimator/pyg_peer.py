"""The estimator's peer: atamp's architecture trained with PyTorch Geometric on the same graphs.

Reads the JSON that `atamp train DATA --domain DOMAIN --export-graphs FILE.json` writes (the
featurised graphs, the training options, the split atamp's training draws and the 10,000 order
pairs it measures), trains the same network — TransformerConv layers with edge features and
leaky ReLU, a mean‖sum readout, one linear output under the floor
p = f + (√(x² + 1) − 1) / β, x = β (z − f) — with the same optimiser, learning rate, batch size, epochs,
loss and label standardisation, keeps the epoch of the lowest held-out MAE (epoch 0 counts),
and writes its held-out MAE and pairwise order accuracy on the same pairs as JSON. The report of
`atamp eval` shows them beside atamp's (`make estimator-peer` runs all of it).

What differs from atamp, by design: the initial parameters and the batches' shuffles are drawn
by PyTorch from `--seed`, not by atamp's ChaCha8 streams, so the two runs are peers, not copies.

    .venv/bin/python bench/estimator/pyg_peer.py graphs.json --out domains/namo/results/estimator-peer.json
"""

import argparse
import copy
import json
import math
import shlex
import sys

import torch
import torch.nn.functional as F
import torch_geometric
from torch_geometric.data import Data
from torch_geometric.loader import DataLoader
from torch_geometric.nn import TransformerConv, global_add_pool, global_mean_pool

EXPORT_VERSION = 1
ADAGRAD_EPS = 1e-10


class Estimator(torch.nn.Module):
    """atamp's estimator: TransformerConv layers, leaky ReLU, mean‖sum readout, linear output."""

    def __init__(self, node_width, edge_width, model, slope):
        super().__init__()
        conv = model["conv"]
        self.slope = slope
        self.layers = torch.nn.ModuleList()
        width = node_width
        for _ in range(model["layers"]):
            self.layers.append(
                TransformerConv(width, conv["out_channels"], heads=conv["heads"], concat=conv["concat"],
                                beta=conv["beta"], root_weight=conv["root_weight"],
                                edge_dim=edge_width if edge_width > 0 else None))
            width = conv["heads"] * conv["out_channels"] if conv["concat"] else conv["out_channels"]
        self.output = torch.nn.Linear(2 * width, 1)

    def forward(self, data):
        x = data.x
        edge_attr = data.edge_attr if data.edge_attr.size(1) > 0 else None
        for layer in self.layers:
            x = F.leaky_relu(layer(x, data.edge_index, edge_attr), negative_slope=self.slope)
        readout = torch.cat([global_mean_pool(x, data.batch), global_add_pool(x, data.batch)], dim=1)
        return self.output(readout).view(-1)


def floored(z, floor, sharpness):
    """p = f + (√(x² + 1) − 1) / β with x = β (z − f), in standardised units, differentiable."""
    squared = (sharpness * (z - floor)) ** 2
    return floor + squared / (torch.sqrt(squared + 1.0) + 1.0) / sharpness


def label_of(z, offset, scale, floor_label, sharpness):
    """A label from one standardised output, in double precision as atamp takes it."""
    floor = (floor_label - offset) / scale
    x = sharpness * (z - floor)
    bend = x * x / (math.hypot(x, 1.0) + 1.0)
    return max(offset + scale * (floor + bend / sharpness), floor_label)


def to_data(graph, node_width, edge_width):
    edges = len(graph["edge_index"][0])
    return Data(
        x=torch.tensor(graph["nodes"], dtype=torch.float32).view(-1, node_width),
        edge_index=torch.tensor(graph["edge_index"], dtype=torch.long).view(2, edges),
        edge_attr=torch.tensor(graph["edge_features"], dtype=torch.float32).view(edges, edge_width),
        y=torch.tensor([graph["label"]], dtype=torch.float64),
    )


def predictions(model, graphs, labels):
    """The labels the model estimates for `graphs`, in order."""
    model.eval()
    estimates = []
    with torch.no_grad():
        for batch in DataLoader(graphs, batch_size=256, shuffle=False):
            estimates.extend(label_of(float(z), *labels) for z in model(batch))
    model.train()
    return estimates


def mae(estimates, graphs):
    return sum(abs(e - float(g.y)) for e, g in zip(estimates, graphs)) / max(len(graphs), 1)


def order_accuracy(estimate_of, label_of_graph, pairs):
    """The share of pairs of unequal labels ordered as their labels, ties counting half."""
    score, counted = 0.0, 0
    for a, b in pairs:
        if label_of_graph[a] == label_of_graph[b]:
            continue
        counted += 1
        # Orders, not a product of differences, as atamp compares them.
        estimates = (estimate_of[a] > estimate_of[b]) - (estimate_of[a] < estimate_of[b])
        labels = (label_of_graph[a] > label_of_graph[b]) - (label_of_graph[a] < label_of_graph[b])
        score += 0.5 if estimates == 0 else 1.0 if estimates == labels else 0.0
    return (score / counted if counted else None), counted


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("export", help="the JSON of `atamp train --export-graphs`")
    parser.add_argument("--out", required=True, help="where to write the figures (JSON)")
    parser.add_argument("--seed", type=int, default=0, help="PyTorch's seed: initial parameters, shuffles")
    parser.add_argument("--command", default=None, help="the command to record (default: this one)")
    arguments = parser.parse_args()
    torch.manual_seed(arguments.seed)
    # One thread, as atamp trains: the order of floating-point sums stays the same run to run.
    torch.set_num_threads(1)

    with open(arguments.export) as file:
        export = json.load(file)
    if export["format_version"] != EXPORT_VERSION:
        sys.exit(f"{arguments.export}: export format {export['format_version']}, this script reads {EXPORT_VERSION}")
    options, floor = export["options"], export["output_floor"]
    if options["loss"] != "Mae" or options["optimiser"] != "Adagrad":
        sys.exit("this peer trains with MAE and AdaGrad only, as atamp's defaults do")
    node_width, edge_width = export["node_width"], export["edge_width"]
    graphs = [to_data(g, node_width, edge_width) for g in export["graphs"]]
    train_graphs = [graphs[i] for i in export["split"]["train"]]
    held_out = [graphs[i] for i in export["split"]["held_out"]]

    train_labels = torch.tensor([float(g.y) for g in train_graphs], dtype=torch.float64)
    if options["normalise_labels"]:
        offset = float(train_labels.mean())
        deviation = float(train_labels.std(unbiased=False))
        scale = deviation if deviation > 1e-9 else 1.0
    else:
        offset, scale = 0.0, 1.0
    labels = (offset, scale, floor["label"], floor["sharpness"])
    standardised_floor = (floor["label"] - offset) / scale

    model = Estimator(node_width, edge_width, options["model"], export["leaky_relu_slope"])
    optimiser = torch.optim.Adagrad(model.parameters(), lr=options["learning_rate"], eps=ADAGRAD_EPS)
    shuffles = torch.Generator().manual_seed(arguments.seed)
    loader = DataLoader(train_graphs, batch_size=options["batch_size"], shuffle=True, generator=shuffles)

    epochs, best = [], None
    for epoch in range(options["epochs"] + 1):
        if epoch > 0:
            for batch in loader:
                targets = ((batch.y - offset) / scale).to(torch.float32)
                outputs = floored(model(batch), standardised_floor, floor["sharpness"])
                loss = F.l1_loss(outputs, targets)
                optimiser.zero_grad()
                loss.backward()
                optimiser.step()
        train_mae = mae(predictions(model, train_graphs, labels), train_graphs)
        held_out_mae = mae(predictions(model, held_out, labels), held_out)
        epochs.append({"epoch": epoch, "train_mae": train_mae, "held_out_mae": held_out_mae})
        print(f"epoch {epoch:>3}: train MAE {train_mae:.4f}, held-out MAE {held_out_mae:.4f}", flush=True)
        if best is None or held_out_mae < best[1]:
            best = (epoch, held_out_mae, copy.deepcopy(model.state_dict()))

    model.load_state_dict(best[2])
    estimates = predictions(model, held_out, labels)
    estimate_of = dict(zip(export["split"]["held_out"], estimates))
    label_of_graph = {i: float(graphs[i].y) for i in export["split"]["held_out"]}
    accuracy, counted = order_accuracy(estimate_of, label_of_graph, export["pairs"])
    figures = {
        "format_version": 1,
        "estimator": "PyTorch Geometric, same architecture and data",
        "held_out_mae": mae(estimates, held_out),
        "order_accuracy": accuracy,
        "order_pairs": counted,
        "seed": export["seed"],
        "peer_seed": arguments.seed,
        "n_train": len(train_graphs),
        "n_held_out": len(held_out),
        "best_epoch": best[0],
        "epochs": epochs,
        "torch_version": torch.__version__,
        "torch_geometric_version": torch_geometric.__version__,
        "command": arguments.command or shlex.join([sys.executable.split("/")[-1], *sys.argv]),
    }
    with open(arguments.out, "w") as file:
        json.dump(figures, file, indent=2)
        file.write("\n")
    order = "-" if accuracy is None else f"{accuracy:.4f}"
    print(f"wrote {arguments.out}: kept epoch {best[0]}, held-out MAE {figures['held_out_mae']:.4f}, "
          f"pairwise order accuracy {order} over {counted} pairs")


if __name__ == "__main__":
    main()
