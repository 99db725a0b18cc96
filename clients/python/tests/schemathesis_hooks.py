"""Schemathesis hooks for test_openapi_fuzz.py (loaded by `hooks` in schemathesis.toml).

The built-in `positive_data_acceptance` check only sees status codes. On the four routes with a
request body the service answers 422 both for "this body is not what the document describes"
(code `invalid_body`: the document is wrong) and for "this body does not fit this env or plant"
(`wrong_shape`, `invalid_config`, `non_finite`, `out_of_bounds`, `numerical`, and a live
episode's `vector_env` and `over_budget`: a rule the document cannot state, such as an action's
length being the env's action dimension).
schemathesis.toml lets 422 through for those routes; this check takes the first kind back.
"""

import json

import schemathesis

# 422 codes whose rule depends on the env, the plant or the server's limits, not on the body's
# shape alone (see README "The service": every error's code).
STATE_DEPENDENT_422 = frozenset(
    {"wrong_shape", "non_finite", "out_of_bounds", "invalid_config", "numerical", "vector_env", "over_budget"}
)


@schemathesis.check
def schema_valid_body_is_understood(ctx, response, case):
    """A request the document calls valid is never answered 400/413/415, nor 422 `invalid_body`."""
    meta = case.meta
    if meta is None or not meta.generation.mode.is_positive:
        return None
    status = response.status_code
    if status in (400, 413, 415):
        raise AssertionError(f"schema-valid request answered {status}: {response.text[:300]}")
    if status != 422:
        return None
    try:
        code = json.loads(response.text)["error"]["code"]
    except (ValueError, KeyError, TypeError):
        raise AssertionError(f"422 without an error code: {response.text[:300]}") from None
    if code not in STATE_DEPENDENT_422:
        raise AssertionError(f"schema-valid request answered 422 `{code}`: {response.text[:300]}")
    return None
