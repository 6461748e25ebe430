import numpy as np
import pytest

from floatroad_runtime import Model, load_preset


@pytest.fixture(scope="session")
def final_model() -> Model:
    return Model(load_preset("thesis-final").road)


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20101)
