"""The paper's tables (Tables 1-4 of Haavaldsen et al.) and ours beside them, as Markdown. Our
rows of Tables 3 and 4 come from `evaluate()` results ({"runs", "summary"})."""

# Table 1: observations of the collected datasets.
PAPER_DATASETS = {'Training (paper, Town01)': 117889, 'Testing (paper, Town02)': 23173}
# Table 2: validation and test loss (MSE of steer, throttle, brake) of the best epoch.
PAPER_LOSSES = {'CNN (paper)': (0.016, 0.023), 'CNN-LSTM (paper)': (0.014, 0.022)}

# Table 3: route completions out of 10 and average route completion (mean, std in %).
PAPER_COMPLETION = {
    'CNN (paper)': {'completions': 2, 'runs': 10, 'mean': 56.0, 'std': 39.0},
    'CNN-LSTM (paper)': {'completions': 5, 'runs': 10, 'mean': 81.0, 'std': 9.0},
}
# Table 4: failures per run (mean, std) by severity.
PAPER_FAILURES = {
    'CNN (paper)': {'minor': (2.10, 1.73), 'moderate': (0.65, 0.99), 'severe': (0.25, 0.44),
                    'catastrophic': (0.23, 0.57)},
    'CNN-LSTM (paper)': {'minor': (2.90, 1.72), 'moderate': (0.10, 0.31),
                         'severe': (0.05, 0.22), 'catastrophic': (0.17, 0.38)},
}
SEVERITIES = ('minor', 'moderate', 'severe', 'catastrophic')


def completion_table(ours):
    """ours: {row name: evaluate() result}. Table 3 with the paper's rows first."""
    lines = ['| Model | Route completions | Avg. route completion |', '| --- | --- | --- |']
    for name, p in PAPER_COMPLETION.items():
        lines.append('| %s | %d/%d | %.0f%% +/- %.0f |' % (name, p['completions'], p['runs'],
                                                         p['mean'], p['std']))
    for name, result in ours.items():
        s = result['summary']
        lines.append('| %s | %d/%d | %.0f%% +/- %.0f |' % (
            name, s['completions'], s['runs'], 100 * s['route_completion_mean'],
            100 * s['route_completion_std']))
    return '\n'.join(lines)


def failures_table(ours):
    """Table 4: failures per run by severity, mean +/- std."""
    lines = ['| Model | Minor | Moderate | Severe | Catastrophic |', '| --- | --- | --- | --- | --- |']
    for name, p in PAPER_FAILURES.items():
        lines.append('| %s | %s |' % (name, ' | '.join('%.2f +/- %.2f' % p[k] for k in SEVERITIES)))
    for name, result in ours.items():
        s = result['summary']
        mean, std = s['failures_per_run'], s.get('failures_per_run_std', {})
        lines.append('| %s | %s |' % (name, ' | '.join(
            '%.2f +/- %.2f' % (mean[k], std.get(k, 0.0)) for k in SEVERITIES)))
    return '\n'.join(lines)


def datasets_table(ours):
    """Table 1. ours: {row name: observations}."""
    lines = ['| Dataset | Observations |', '| --- | --- |']
    for name, n in list(PAPER_DATASETS.items()) + list(ours.items()):
        lines.append('| %s | %s |' % (name, '{:,}'.format(int(n)).replace(',', ' ')))
    return '\n'.join(lines)


def loss_table(ours):
    """Table 2. ours: {row name: (validation loss, test loss)}."""
    lines = ['| Model | Validation loss | Test loss |', '| --- | --- | --- |']
    for name, (val, test) in list(PAPER_LOSSES.items()) + list(ours.items()):
        lines.append('| %s | %.3f | %.3f |' % (name, val, test))
    return '\n'.join(lines)
