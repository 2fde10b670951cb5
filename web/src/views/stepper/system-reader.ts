/** The C2 family's tridiagonal system and its recorded steps, read by the Thomas algorithm's names. */

import { pairAt } from '../../core/layout';
import type { TridiagonalSystem, Vec2 } from '../../core/types';
import type { Coordinate } from './slope-parts';
import type { StepInput } from './step-types';

/**
 * Reads the system and its recorded steps by the Thomas algorithm's names: row i is
 * a_i m_{i-1} + b_i m_i + c_i m_{i+1} = d_i. For a cyclic system the algorithm runs on A'
 * (no corners, b'_0 = b_0 - γ, b'_{n-1} = b_{n-1} - a_0 c_{n-1}/γ).
 */
export class SystemReader {
  readonly n: number;
  readonly cyclic: boolean;
  readonly system: TridiagonalSystem;
  readonly input: StepInput;

  constructor(system: TridiagonalSystem, input: StepInput) {
    this.system = system;
    this.input = input;
    this.n = system.diagonal.length;
    this.cyclic = system.cyclic;
  }

  a(i: number): number {
    return this.system.lower[i] ?? Number.NaN;
  }
  b(i: number): number {
    return this.system.diagonal[i] ?? Number.NaN;
  }
  c(i: number): number {
    return this.system.upper[i] ?? Number.NaN;
  }
  d(i: number): Vec2 {
    return pairAt(this.system.rhs, i);
  }
  /** γ of Sherman-Morrison (cyclic only). */
  get gamma(): number {
    return this.system.steps.cyclic?.gamma ?? Number.NaN;
  }
  /** The entries of the matrix the Thomas algorithm runs on: A itself (open) or A' (cyclic). */
  bandA(i: number): number {
    return i === 0 ? 0 : this.a(i);
  }
  bandB(i: number): number {
    if (!this.cyclic) return this.b(i);
    if (i === 0) return this.b(0) - this.gamma;
    if (i === this.n - 1) return this.b(i) - (this.a(0) * this.c(this.n - 1)) / this.gamma;
    return this.b(i);
  }
  bandC(i: number): number {
    return i === this.n - 1 ? 0 : this.c(i);
  }
  w(i: number): number {
    return this.system.steps.pivot[i] ?? Number.NaN;
  }
  cPrime(i: number): number {
    return this.system.steps.upperPrime[i] ?? Number.NaN;
  }
  dPrime(i: number): Vec2 {
    return pairAt(this.system.steps.rhsPrime, i);
  }
  /** The back substitution's result: the slopes (open) or ŷ, the solution of A' ŷ = d (cyclic). */
  x(i: number): Vec2 {
    return pairAt(this.system.steps.solution, i);
  }
  /** The symbol of the back substitution's unknown: m_i (open) or \hat m_i (cyclic). */
  xSymbol(i: number | string, c?: Coordinate): string {
    const base = c === undefined ? 'm' : `${c}'`;
    return this.cyclic ? `\\hat{${base}}_{${i}}` : `${base}_{${i}}`;
  }
}
