"""The server's Prometheus metrics, with prometheus_client (what every Prometheus exporter
uses). One registry per app, so that several apps in one process (the tests) count apart."""

from __future__ import annotations

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram, generate_latest
from prometheus_client.exposition import CONTENT_TYPE_LATEST

from ecqa.readings import NAMES

# Latency buckets in seconds: a cached small model answers in tens of ms, a 7B one in seconds.
BUCKETS = (0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0)
# Confidence buckets: the low ones are where a robot should ask back, the high ones most answers
CONFIDENCE_BUCKETS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99, 1.0)
CONTENT_TYPE = CONTENT_TYPE_LATEST


class Metrics:
    def __init__(self):
        r = self.registry = CollectorRegistry()
        self.requests = Counter("ecqa_requests", "HTTP requests by route and status.",
                                ["method", "route", "status"], registry=r)
        self.latency = Histogram("ecqa_request_duration_seconds", "Request latency, queue wait included.",
                                 ["route"], buckets=BUCKETS, registry=r)
        self.tokens = Counter("ecqa_tokens", "Tokens through the model, by kind (prompt tokens include cached ones).",
                              ["kind"], registry=r)
        self.errors = Counter("ecqa_model_errors", "Requests the model could not answer with a valid result.",
                              ["code"], registry=r)
        self.queue_depth = Gauge("ecqa_queue_depth", "Requests waiting for a model instance.", registry=r)
        self.in_flight = Gauge("ecqa_in_flight", "Requests a model instance is working on.", registry=r)
        self.instances = Gauge("ecqa_instances", "Engines loaded: model copies (instances) x parallel decoders of each.", registry=r)
        self.ready = Gauge("ecqa_ready", "1 when the model is loaded and the server takes requests.", registry=r)
        self.grammar_fallbacks = Gauge("ecqa_grammar_fallbacks", "Parses decoded under the pattern grammar alone "
                                       "after the question's grammar failed (llguidance's work bound).", registry=r)
        self.fixes = Gauge("ecqa_answer_fixes", "Parses redone by a reading, by its name "
                           "(ecqa.readings.NAMES; docs/pattern-readings.md).", ["reading"], registry=r)
        self.confidence = Histogram("ecqa_parse_confidence", "The confidence of each pattern served (a fall in it "
                                    "is questions unlike those the model was tuned on).", buckets=CONFIDENCE_BUCKETS,
                                    registry=r)
        for kind in ("prompt", "generated"):
            self.tokens.labels(kind)  # present at 0 from the start

    def observe(self, method: str, route: str, status: int, seconds: float) -> None:
        self.requests.labels(method, route, str(status)).inc()
        self.latency.labels(route).observe(seconds)

    def add_tokens(self, prompt: int, generated: int) -> None:
        self.tokens.labels("prompt").inc(prompt)
        self.tokens.labels("generated").inc(generated)

    def observe_confidence(self, confidence: float | None) -> None:
        if confidence is not None:
            self.confidence.observe(confidence)

    def model_error(self, code: str) -> None:
        """Why a 200 was not possible: unparseable, deadline_exceeded, upstream_error."""
        self.errors.labels(code).inc()

    def render(self, pool, ready: bool) -> bytes:
        # the pool's state is read when scraped, not pushed at every change
        self.queue_depth.set(pool.waiting if pool else 0)
        self.in_flight.set(pool.in_flight if pool else 0)
        self.instances.set(len(pool.engines) if pool else 0)
        self.ready.set(int(ready))
        self.grammar_fallbacks.set(sum(getattr(e, "grammar_fallbacks", 0) for e in pool.engines) if pool else 0)
        for name in NAMES:  # engines without the readings (transformers, openai) count none
            self.fixes.labels(name).set(sum(getattr(e, "fixes", {}).get(name, 0) for e in pool.engines) if pool else 0)
        return generate_latest(self.registry)
