"""Request and response bodies. Field limits that depend on settings (question length, batch
size) are checked in the routes, with messages that say the limit."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, StrictInt, StrictStr

Perception = Literal["remote", "close"]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")  # a misspelt field is a 422, not ignored


N_BEST = Field(default=1, ge=1, le=5, description="with the pattern, up to n_best - 1 alternatives: the next most "
                "probable valid patterns, each with its confidence (llama-cpp; one redecode each)")


class ParseRequest(_Strict):
    question: StrictStr = Field(examples=["What color is the sofa in the living room?"])
    n_best: StrictInt = N_BEST


class BatchParseRequest(_Strict):
    questions: list[StrictStr] = Field(examples=[["Where are the keys?", "Is the door open?"]])
    n_best: StrictInt = N_BEST


class Alternative(BaseModel):
    """Another reading of the question: the next most probable valid pattern."""

    pattern: str
    parsed: dict
    perception: Perception | None
    confidence: float | None


class PerceiveRequest(_Strict):
    attribute: StrictStr = Field(examples=["material"])
    object: StrictStr | None = Field(default=None, examples=["table"])


class ParseResponse(BaseModel):
    pattern: str = Field(description="the text form (PATTERNS.md)", examples=["V2 living room > V3 sofa > A color"])
    parsed: dict = Field(description="the JSON form; target.perception is set for an attribute target")
    perception: Perception | None
    confidence: float | None = Field(
        default=None, ge=0, le=1, description="how likely the pattern is right (perception aside): calibrated on "
        "questions people wrote where the model has a calibration (/v1/models: calibrated), else the probability of "
        "the model's choices under the grammar; null where the engine gives none (transformers, openai)")
    alternatives: list[Alternative] = Field(default_factory=list, description="n_best > 1: the next readings, "
                                            "most probable first")
    model: str
    timing_ms: dict[str, float] = Field(description="queue, parse, perceive (when asked), total")
    tokens: dict[str, int] = Field(description="prompt and generated tokens")


class BatchItem(BaseModel):
    """One question of a batch: a result, or the error that question got."""

    pattern: str | None = None
    parsed: dict | None = None
    perception: Perception | None = None
    confidence: float | None = None  # as in ParseResponse
    alternatives: list[Alternative] = Field(default_factory=list)
    error: dict | None = None


class BatchParseResponse(BaseModel):
    results: list[BatchItem]
    model: str
    timing_ms: dict[str, float]


class PerceiveResponse(BaseModel):
    perception: Perception
    model: str
    timing_ms: dict[str, float]


class ModelInfo(BaseModel):
    id: str
    object: Literal["model"] = "model"
    engine: str
    owned_by: str = "ecqa"
    draft_tokens: int | None = None  # llama-cpp: lookup draft tokens per pass (prompt_lookup auto: chosen at load)
    calibrated: bool | None = None  # llama-cpp: whether the confidences are calibrated (MODEL.gguf.confidence.json)
    fast_forward: bool | None = None  # llama-cpp: forced tokens written in the next pass (fast_forward auto: chosen at load)


class ModelList(BaseModel):
    object: Literal["list"] = "list"
    data: list[ModelInfo]


class ErrorBody(BaseModel):
    code: str
    message: str
    detail: dict | list | None = None


class ErrorResponse(BaseModel):
    error: ErrorBody
