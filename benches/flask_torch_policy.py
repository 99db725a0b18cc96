#!/usr/bin/env python3
"""The usual Python way to serve a trained policy (Flask + a PyTorch MLP), for
`mtlhrl bench service --compare`: the same routes' shapes as mtlhrl's
`POST /v1/policies/{run_id}/act` and the same greedy computation as the SAC run the benchmark
trains there: normalize the observation, run the actor MLP (`--depth` hidden layers of `--width`,
ReLU, output mean and log std), take tanh of the mean, scale it to the action box.

    POST /act {"observation": [..]} -> {"action": [..]}
    POST /act {"observations": [[..], ..]} -> {"actions": [[..], ..]}  (one batched forward pass)

The weights are PyTorch's default initialization, not the trained ones: the benchmark times the
serving, which does the same arithmetic whatever the weights. Inference runs under
`torch.inference_mode()` in float32 on PyTorch's default threads (this machine's cores).
Flask's development server (werkzeug, threaded) closes the connection after every reply; the
benchmark client reconnects. Prints "listening <port>".
"""

import argparse
import logging
import os

import torch
import torch.nn as nn
from flask import Flask, jsonify, request


def actor(obs, act, width, depth):
    layers, size = [], obs
    for _ in range(depth):
        layers += [nn.Linear(size, width), nn.ReLU()]
        size = width
    layers.append(nn.Linear(size, 2 * act))
    return nn.Sequential(*layers).eval()


def serve(args):
    net = actor(args.obs, args.act, args.width, args.depth)
    mean = torch.zeros(args.obs)
    std = torch.ones(args.obs)
    center = torch.zeros(args.act)
    half_width = torch.full((args.act,), args.half_width)
    app = Flask(__name__)

    def greedy(rows):
        with torch.inference_mode():
            x = torch.tensor(rows, dtype=torch.float32)
            x = ((x - mean) / std).clamp(-10.0, 10.0)
            mu = net(x)[:, : args.act]
            return (center + half_width * torch.tanh(mu)).tolist()

    @app.post("/act")
    def act():
        body = request.get_json()
        if "observation" in body:
            return jsonify(action=greedy([body["observation"]])[0])
        return jsonify(actions=greedy(body["observations"]))

    return app


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--port", type=int, default=5000)
    parser.add_argument("--obs", type=int, default=8)
    parser.add_argument("--act", type=int, default=8)
    parser.add_argument("--width", type=int, default=256)
    parser.add_argument("--depth", type=int, default=2)
    parser.add_argument("--half-width", type=float, default=100.0)
    args = parser.parse_args()
    app = serve(args)
    logging.getLogger("werkzeug").setLevel(logging.ERROR)
    print(f"listening {args.port} torch {torch.__version__} threads {torch.get_num_threads()}", flush=True)
    # The reader of that line may close the pipe: send Flask's own banner elsewhere.
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    app.run(host="127.0.0.1", port=args.port)
