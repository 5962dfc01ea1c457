"""Prometheus text exposition, by hand: prometheus_client is not a dependency, and four metric
families do not need one. Updated from the event loop only, so no locks."""

from __future__ import annotations

from collections import defaultdict

# Latency buckets in seconds: a cached small model answers in tens of ms, a 7B one in seconds.
BUCKETS = (0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0)


class Metrics:
    def __init__(self):
        self.requests: dict[tuple[str, str, int], int] = defaultdict(int)  # (method, route, status)
        self.latency: dict[str, list[int]] = {}   # route -> count per bucket (+Inf last)
        self.latency_sum: dict[str, float] = defaultdict(float)
        self.tokens = {"prompt": 0, "generated": 0}
        self.model_errors: dict[str, int] = defaultdict(int)  # why a 200 was not possible: unparseable, deadline, ...

    def observe(self, method: str, route: str, status: int, seconds: float) -> None:
        self.requests[(method, route, status)] += 1
        counts = self.latency.setdefault(route, [0] * (len(BUCKETS) + 1))
        for i, b in enumerate(BUCKETS):
            if seconds <= b:
                counts[i] += 1
                break
        else:
            counts[-1] += 1
        self.latency_sum[route] += seconds

    def add_tokens(self, prompt: int, generated: int) -> None:
        self.tokens["prompt"] += prompt
        self.tokens["generated"] += generated

    def render(self, pool, ready: bool) -> str:
        out = ["# HELP ecqa_requests_total HTTP requests by route and status.",
               "# TYPE ecqa_requests_total counter"]
        for (method, route, status), n in sorted(self.requests.items()):
            out.append(f'ecqa_requests_total{{method="{method}",route="{route}",status="{status}"}} {n}')
        out += ["# HELP ecqa_request_duration_seconds Request latency, queue wait included.",
                "# TYPE ecqa_request_duration_seconds histogram"]
        for route, counts in sorted(self.latency.items()):
            cum = 0
            for b, n in zip((*BUCKETS, "+Inf"), counts):
                cum += n
                out.append(f'ecqa_request_duration_seconds_bucket{{route="{route}",le="{b}"}} {cum}')
            out.append(f'ecqa_request_duration_seconds_sum{{route="{route}"}} {self.latency_sum[route]:.6f}')
            out.append(f'ecqa_request_duration_seconds_count{{route="{route}"}} {cum}')
        out += ["# HELP ecqa_queue_depth Requests waiting for a model instance.", "# TYPE ecqa_queue_depth gauge",
                f"ecqa_queue_depth {pool.waiting if pool else 0}",
                "# HELP ecqa_in_flight Requests a model instance is working on.", "# TYPE ecqa_in_flight gauge",
                f"ecqa_in_flight {pool.in_flight if pool else 0}",
                "# HELP ecqa_instances Model instances loaded.", "# TYPE ecqa_instances gauge",
                f"ecqa_instances {len(pool.engines) if pool else 0}",
                "# HELP ecqa_ready 1 when the model is loaded and the server takes requests.",
                "# TYPE ecqa_ready gauge", f"ecqa_ready {int(ready)}",
                "# HELP ecqa_tokens_total Tokens through the model, by kind (prompt tokens include cached ones).",
                "# TYPE ecqa_tokens_total counter"]
        for kind, n in self.tokens.items():
            out.append(f'ecqa_tokens_total{{kind="{kind}"}} {n}')
        out += ["# HELP ecqa_model_errors_total Requests the model could not answer with a valid result.",
                "# TYPE ecqa_model_errors_total counter"]
        for code, n in sorted(self.model_errors.items()):
            out.append(f'ecqa_model_errors_total{{code="{code}"}} {n}')
        return "\n".join(out) + "\n"
