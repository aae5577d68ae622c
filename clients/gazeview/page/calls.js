// gazed's unary gRPC methods through gazeview: POST /api/call/<Method> with the request as
// JSON. Resolves with the reply; rejects with {code, reason, field, message}.
export async function callGazed(method, request) {
  let response;
  try {
    response = await fetch(`/api/call/${method}`, {
      method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(request),
    });
  } catch (error) {
    throw { code: 'UNAVAILABLE', message: `gazeview did not answer (${error.message}): is it still running?` };
  }
  let body;
  try { body = await response.json(); } catch (error) {
    throw { code: 'INTERNAL', message: `gazeview answered HTTP ${response.status} without JSON` };
  }
  if (!body.ok) throw body.error;
  return body.reply;
}

// "NOT_FOUND (NEVER_NAMED, field word): no object is called 'boat'", as gazectl says it.
export function describeError(error) {
  const why = error.reason ? ` (${error.reason}${error.field ? ', field ' + error.field : ''})` : '';
  return `${error.code}${why}: ${error.message}`;
}
