//! The pages and their assets, compiled into the binary (no CDN, no network).

use axum::http::{header, StatusCode};
use axum::response::{Html, IntoResponse, Response};
use axum::routing::get;
use axum::Router;

/// The pages: one HTML file each, sharing one script and one style sheet.
/// The design page is `/`; `/analyze`, `/tabletop` and `/sweep` the others.
pub fn router() -> Router {
    Router::new()
        .route("/", get(|| page(&PAGES[0])))
        .route("/analyze", get(|| page(&PAGES[1])))
        .route("/tabletop", get(|| page(&PAGES[2])))
        .route("/sweep", get(|| page(&PAGES[3])))
        .route("/assets/app.js", get(|| asset("text/javascript; charset=utf-8", include_str!("assets/app.js"))))
        .route("/assets/app.css", get(|| asset("text/css; charset=utf-8", include_str!("assets/app.css"))))
        .route("/favicon.ico", get(|| asset("image/svg+xml", include_str!("assets/favicon.svg"))))
        // The example survey of the repository, for the analysis page's "load the example".
        .route(
            "/assets/example-survey.csv",
            get(|| asset("text/csv; charset=utf-8", include_str!("../../../examples/survey-tabletop.csv"))),
        )
}

/// Where a page takes the shared rider and air inputs.
const RIDER_FIELDS_MARK: &str =
    "      <!-- rider-fields: the shared \"Rider and air\" inputs, filled in by pages.rs -->\n";

/// The four pages with the "Rider and air" inputs they share written once
/// (`assets/rider-fields.html`), put together on first use.
static PAGES: std::sync::LazyLock<[String; 4]> = std::sync::LazyLock::new(|| {
    let rider = include_str!("assets/rider-fields.html");
    [
        include_str!("assets/design.html"),
        include_str!("assets/analyze.html"),
        include_str!("assets/tabletop.html"),
        include_str!("assets/sweep.html"),
    ]
    .map(|html| html.replacen(RIDER_FIELDS_MARK, rider, 1))
});

async fn page(html: &'static str) -> Response {
    // The pages may talk only to this server: the policy makes a stray
    // external fetch fail loudly in the browser instead of leaking.
    (
        [(
            header::CONTENT_SECURITY_POLICY,
            "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; connect-src 'self'",
        )],
        Html(html),
    )
        .into_response()
}

async fn asset(content_type: &'static str, body: &'static str) -> Response {
    ([(header::CONTENT_TYPE, content_type), (header::CACHE_CONTROL, "no-cache")], body).into_response()
}

/// A plain 404 page.
pub fn not_found() -> Response {
    (
        StatusCode::NOT_FOUND,
        Html("<!doctype html><title>Not found</title><p>Not found. <a href=\"/\">Design a jump</a>.</p>"),
    )
        .into_response()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_page_has_the_shared_rider_inputs_once() {
        for html in PAGES.iter() {
            assert!(!html.contains("rider-fields"), "a page still holds the mark");
            assert_eq!(html.matches(r#"name="mass_kg""#).count(), 1);
            assert_eq!(html.matches(r#"name="no_drag""#).count(), 1);
        }
    }
}
