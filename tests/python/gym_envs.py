"""Environments that follow Gymnasium's documented API without needing Gymnasium: the test suite's stand-ins for
CartPole-v1 and Pendulum-v1 (the `python` task and the bridge are tested on them; when the real gymnasium is
importable the same tests compare against it).

Physics, limits and rewards are those of Gymnasium's classic-control environments (gymnasium/envs/classic_control/
cartpole.py and pendulum.py, Farama Foundation, MIT licence), written here from their documented equations;
reset(seed) draws the start from numpy.random.default_rng(seed), which is what gymnasium.utils.seeding.np_random
gives, so the same seed starts the same episode as gymnasium.make("CartPole-v1").
"""
import math
import types

import numpy as np


class Discrete:
    """Gymnasium's Discrete(n, start) as far as the bridge reads it."""

    def __init__(self, n, start=0):
        self.n, self.start = int(n), int(start)
        self.shape, self.dtype = (), np.int64

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and self.start <= x < self.start + self.n


class Box:
    """Gymnasium's Box(low, high, shape, dtype) as far as the bridge reads it."""

    def __init__(self, low, high, dtype=np.float32):
        self.low, self.high = np.asarray(low, dtype=dtype), np.asarray(high, dtype=dtype)
        self.shape, self.dtype = self.low.shape, np.dtype(dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))


class CartPole:
    """CartPole-v1: push the cart left (0) or right (1); +1 per step until the pole falls or 500 steps."""

    gravity, masscart, masspole, length, force_mag, tau = 9.8, 1.0, 0.1, 0.5, 10.0, 0.02
    theta_threshold, x_threshold = 12 * 2 * math.pi / 360, 2.4

    def __init__(self, max_episode_steps=500):
        high = np.array([self.x_threshold * 2, np.inf, self.theta_threshold * 2, np.inf], dtype=np.float32)
        self.observation_space = Box(-high, high)
        self.action_space = Discrete(2)
        self.spec = types.SimpleNamespace(max_episode_steps=max_episode_steps, reward_threshold=475.0)
        self.state = None

    def reset(self, seed=None, options=None):
        self.np_random = np.random.default_rng(seed)
        self.state = self.np_random.uniform(low=-0.05, high=0.05, size=(4,))
        return np.array(self.state, dtype=np.float32), {}

    def step(self, action):
        if not self.action_space.contains(action):
            raise ValueError(f"{action!r} ({type(action)}) invalid")
        x, x_dot, theta, theta_dot = self.state
        force = self.force_mag if action == 1 else -self.force_mag
        costheta, sintheta = np.cos(theta), np.sin(theta)
        total_mass = self.masspole + self.masscart
        polemass_length = self.masspole * self.length
        temp = (force + polemass_length * np.square(theta_dot) * sintheta) / total_mass
        thetaacc = (self.gravity * sintheta - costheta * temp) / (
            self.length * (4.0 / 3.0 - self.masspole * np.square(costheta) / total_mass))
        xacc = temp - polemass_length * thetaacc * costheta / total_mass
        x, x_dot = x + self.tau * x_dot, x_dot + self.tau * xacc
        theta, theta_dot = theta + self.tau * theta_dot, theta_dot + self.tau * thetaacc
        self.state = np.array((x, x_dot, theta, theta_dot), dtype=np.float64)
        terminated = bool(x < -self.x_threshold or x > self.x_threshold or theta < -self.theta_threshold
                          or theta > self.theta_threshold)
        return np.array(self.state, dtype=np.float32), 1.0, terminated, False, {}


class VectorCartPole:
    """num_envs CartPoles stepped together, in the shape of Gymnasium's VectorEnv (rows are environments). After an
    environment's episode ends its values are not read by neuroevo, so there is no automatic reset here."""

    def __init__(self, num_envs, max_episode_steps=500):
        self.num_envs = num_envs
        self.envs = [CartPole(max_episode_steps) for _ in range(num_envs)]
        self.single_observation_space = self.envs[0].observation_space
        self.single_action_space = self.envs[0].action_space
        self.spec = self.envs[0].spec

    def reset(self, seed=None, options=None):
        seeds = seed if seed is not None else [None] * self.num_envs
        return np.stack([e.reset(seed=s)[0] for e, s in zip(self.envs, seeds)]), {}

    def step(self, actions):
        out = [e.step(int(a)) if e.state is not None else (None, 0.0, True, False, {})
               for e, a in zip(self.envs, actions)]
        return (np.stack([o[0] for o in out]), np.array([o[1] for o in out]), np.array([o[2] for o in out]),
                np.array([o[3] for o in out]), {})


class Pendulum:
    """Pendulum-v1: swing a pendulum up and hold it with a torque in [-2, 2]; 200 steps, reward ≤ 0."""

    max_speed, max_torque, dt, g, m, l = 8.0, 2.0, 0.05, 10.0, 1.0, 1.0

    def __init__(self, g=10.0):
        self.g = g
        high = np.array([1.0, 1.0, self.max_speed], dtype=np.float32)
        self.observation_space = Box(-high, high)
        self.action_space = Box([-self.max_torque], [self.max_torque])
        self.spec = types.SimpleNamespace(max_episode_steps=200, reward_threshold=None)

    def reset(self, seed=None, options=None):
        self.np_random = np.random.default_rng(seed)
        self.state = self.np_random.uniform(low=[-math.pi, -1.0], high=[math.pi, 1.0])
        return self._obs(), {}

    def _obs(self):
        th, thdot = self.state
        return np.array([np.cos(th), np.sin(th), thdot], dtype=np.float32)

    def step(self, u):
        th, thdot = self.state
        u = float(np.clip(u, -self.max_torque, self.max_torque)[0])
        th_norm = ((th + math.pi) % (2 * math.pi)) - math.pi
        cost = th_norm**2 + 0.1 * thdot**2 + 0.001 * u**2
        newthdot = thdot + (3 * self.g / (2 * self.l) * np.sin(th) + 3.0 / (self.m * self.l**2) * u) * self.dt
        newthdot = float(np.clip(newthdot, -self.max_speed, self.max_speed))
        self.state = np.array([th + newthdot * self.dt, newthdot])
        return self._obs(), -cost, False, False, {}


class Faulty(CartPole):
    """A CartPole that goes wrong on purpose (`fault`): raises in step, returns a wrong observation, NaN, or four
    values from step, after `after` steps."""

    def __init__(self, fault="raise", after=3):
        super().__init__()
        self.fault, self.after = fault, after

    def reset(self, seed=None, options=None):
        self.count = 0
        return super().reset(seed=seed)

    def step(self, action):
        obs, reward, terminated, truncated, info = super().step(action)
        self.count += 1
        if self.count >= self.after:
            if self.fault == "raise":
                raise RuntimeError("the cart fell off the table")
            if self.fault == "shape":
                return obs[:3], reward, terminated, truncated, info
            if self.fault == "nan":
                obs[1] = np.nan
            if self.fault == "four":
                return obs, reward, terminated, info
        return obs, reward, terminated, truncated, info


class SlowCartPole(CartPole):
    """A CartPole whose step takes `delay` seconds: a command-line run is interrupted while Python steps."""

    def __init__(self, delay=0.0005):
        super().__init__()
        self.delay = delay

    def step(self, action):
        import time
        time.sleep(self.delay)
        return super().step(action)
